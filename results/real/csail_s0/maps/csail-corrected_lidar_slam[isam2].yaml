image: csail-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -12.446193143019899
- -41.25748929496457
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
