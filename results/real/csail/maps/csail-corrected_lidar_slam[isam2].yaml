image: csail-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -20.582589327267975
- -39.54938693250967
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
