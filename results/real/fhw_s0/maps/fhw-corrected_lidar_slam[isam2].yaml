image: fhw-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -5.98880118197286
- -31.174387044539415
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
