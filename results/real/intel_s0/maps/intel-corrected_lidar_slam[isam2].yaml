image: intel-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -20.861610569887873
- -24.1061363487228
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
