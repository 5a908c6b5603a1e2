image: env1_office_t00_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -1.1359260504863675
- -1.1979182115074116
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
