image: intel-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -20.94368041292875
- -24.079829311246755
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
