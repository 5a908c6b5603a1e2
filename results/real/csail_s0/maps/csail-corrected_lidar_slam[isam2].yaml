image: csail-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -12.452402491404072
- -41.350725956135236
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
