image: aces-corrected_lidar_slam[isam2].pgm
resolution: 0.1
origin:
- -27.427497007735866
- -48.538360481090564
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
