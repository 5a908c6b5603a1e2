image: fhw-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -24.771200641347207
- -30.98593237113274
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
