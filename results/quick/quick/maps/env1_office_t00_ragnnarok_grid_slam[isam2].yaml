image: env1_office_t00_ragnnarok_grid_slam[isam2].pgm
resolution: 0.1
origin:
- -1.0898367208216602
- -1.1870875297908086
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
