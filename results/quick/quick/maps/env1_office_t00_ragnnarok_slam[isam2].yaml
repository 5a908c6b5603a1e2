image: env1_office_t00_ragnnarok_slam[isam2].pgm
resolution: 0.1
origin:
- -1.6770258406562624
- 0.1659597536198696
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
