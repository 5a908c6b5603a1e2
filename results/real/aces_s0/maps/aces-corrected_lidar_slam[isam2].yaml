image: aces-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -27.429464079736505
- -48.55363442529731
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
