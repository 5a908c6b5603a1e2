image: env1_office_t00_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -1.0940638396925184
- -1.145355138874626
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
