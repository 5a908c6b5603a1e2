image: intel-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -20.986594532989226
- -24.102877939911618
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
