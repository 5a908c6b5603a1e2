image: csail-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -12.458737472062968
- -41.27328607141
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
