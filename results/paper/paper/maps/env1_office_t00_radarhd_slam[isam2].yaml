image: env1_office_t00_radarhd_slam[isam2].pgm
resolution: 0.1
origin:
- -1.9224370556636083
- -1.9775090057109317
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
