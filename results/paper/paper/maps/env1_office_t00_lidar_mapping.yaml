image: env1_office_t00_lidar_mapping.pgm
resolution: 0.1
origin:
- -1.0731862360079694
- -1.0800072960125178
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
