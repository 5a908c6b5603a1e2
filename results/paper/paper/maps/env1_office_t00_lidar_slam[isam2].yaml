image: env1_office_t00_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -1.1377616576955343
- -1.1966846469248638
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
