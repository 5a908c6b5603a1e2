image: freiburg-079-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -25.583822572710496
- -9.240862863375781
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
