image: env1_office_t00_oracle_slam[isam2].pgm
resolution: 0.1
origin:
- -1.197548485598178
- -1.4610617692399472
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
