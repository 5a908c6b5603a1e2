image: csail-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -12.443403120201316
- -41.29354000300572
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
