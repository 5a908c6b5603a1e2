image: plan_002.pgm
resolution: 0.05
origin:
- -1.0779863887142858
- -1.1721805385809265
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
