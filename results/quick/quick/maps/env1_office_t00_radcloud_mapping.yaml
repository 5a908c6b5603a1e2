image: env1_office_t00_radcloud_mapping.pgm
resolution: 0.1
origin:
- 2.9006725830425855
- 7.03811761396719
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
