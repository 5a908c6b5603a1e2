image: env1_office_t00_ragnnarok_velocity_slam[isam2].pgm
resolution: 0.1
origin:
- -5.550192839379256
- -5.008621317914779
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
