image: aces-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -27.427480817054427
- -48.53869650813182
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
