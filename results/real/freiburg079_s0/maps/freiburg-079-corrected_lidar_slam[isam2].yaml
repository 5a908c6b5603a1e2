image: freiburg-079-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -25.469518049585567
- -9.249316153941455
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
