image: env1_office_t00_radarhd_slam[isam2].pgm
resolution: 0.1
origin:
- -1.9238823303256982
- -1.9778176979415
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
