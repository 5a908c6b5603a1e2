image: freiburg-079-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -25.469496998108845
- -9.247899779827582
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
