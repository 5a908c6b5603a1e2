image: fhw-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -6.420949766656585
- -31.115597167639756
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
