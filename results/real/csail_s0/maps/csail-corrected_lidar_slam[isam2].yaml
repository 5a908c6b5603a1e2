image: csail-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -12.464185303498905
- -41.25667688997483
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
