image: env1_office_t00_ragnnarok_grid_slam[isam2].pgm
resolution: 0.1
origin:
- -2.30633650440559
- -3.8394065228105436
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
