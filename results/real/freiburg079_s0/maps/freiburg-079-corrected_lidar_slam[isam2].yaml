image: freiburg-079-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -25.48770346378786
- -9.243744103908549
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
