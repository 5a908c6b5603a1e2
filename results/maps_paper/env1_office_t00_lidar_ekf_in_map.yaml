image: env1_office_t00_lidar_ekf_in_map.pgm
resolution: 0.1
origin:
- -1.0729271360827735
- -1.0810873497319538
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
