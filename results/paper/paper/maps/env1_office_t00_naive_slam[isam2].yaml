image: env1_office_t00_naive_slam[isam2].pgm
resolution: 0.1
origin:
- -5.554687200212351
- -7.30051697843083
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
