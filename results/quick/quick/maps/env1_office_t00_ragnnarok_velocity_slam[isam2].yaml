image: env1_office_t00_ragnnarok_velocity_slam[isam2].pgm
resolution: 0.1
origin:
- -5.022232316374966
- -2.4277667456180394
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
