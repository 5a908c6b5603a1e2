image: env1_office_t00_radcloud_slam[isam2].pgm
resolution: 0.1
origin:
- -2.6119346146029185
- -1.8080993628383002
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
