image: fhw-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -5.956187148525843
- -31.17283936728456
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
