image: env1_office_t00_radcloud_slam[isam2].pgm
resolution: 0.1
origin:
- -1.1195841168814136
- -3.3610990499031996
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
