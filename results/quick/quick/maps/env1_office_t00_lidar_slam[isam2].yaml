image: env1_office_t00_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -1.1254491814357088
- -1.1436304388661203
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
