image: freiburg-079-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -25.740129123402802
- -9.497234191816029
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
