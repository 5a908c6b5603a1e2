image: fhw-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -6.067052188690919
- -31.172033998908567
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
