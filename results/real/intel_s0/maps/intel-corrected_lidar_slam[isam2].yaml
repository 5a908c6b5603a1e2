image: intel-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -21.30827821031336
- -24.097378876050712
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
