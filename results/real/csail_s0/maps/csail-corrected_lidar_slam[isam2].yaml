image: csail-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -12.458737485456318
- -41.27328606017035
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
