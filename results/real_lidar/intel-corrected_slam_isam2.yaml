image: intel-corrected_slam_isam2.pgm
resolution: 0.05
origin:
- -20.89221226828081
- -24.202784046803885
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
