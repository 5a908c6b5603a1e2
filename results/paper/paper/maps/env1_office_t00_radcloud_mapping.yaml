image: env1_office_t00_radcloud_mapping.pgm
resolution: 0.1
origin:
- -3.8267716515314114
- -2.046258507190623
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
