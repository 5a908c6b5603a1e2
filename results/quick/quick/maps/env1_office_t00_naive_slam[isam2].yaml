image: env1_office_t00_naive_slam[isam2].pgm
resolution: 0.1
origin:
- -3.9451983895904448
- 1.134066414767684
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
