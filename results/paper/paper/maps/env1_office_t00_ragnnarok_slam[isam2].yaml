image: env1_office_t00_ragnnarok_slam[isam2].pgm
resolution: 0.1
origin:
- -2.275706100316283
- -3.698484488694927
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
