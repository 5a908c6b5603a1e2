image: fhw-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -6.067047047257464
- -31.172034222613927
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
