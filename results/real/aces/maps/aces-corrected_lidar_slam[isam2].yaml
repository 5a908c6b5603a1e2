image: aces-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -32.15615644665366
- -48.274934396537176
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
