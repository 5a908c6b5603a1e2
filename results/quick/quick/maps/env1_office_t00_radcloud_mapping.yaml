image: env1_office_t00_radcloud_mapping.pgm
resolution: 0.1
origin:
- -1.764957318954811
- -1.1135103348019895
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
