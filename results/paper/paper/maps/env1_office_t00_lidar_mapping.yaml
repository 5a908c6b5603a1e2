image: env1_office_t00_lidar_mapping.pgm
resolution: 0.1
origin:
- -1.0942021090663916
- -1.0755460226044304
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
