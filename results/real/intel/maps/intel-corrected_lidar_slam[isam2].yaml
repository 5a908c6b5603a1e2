image: intel-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -15.564156410545182
- -27.82329946838934
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
