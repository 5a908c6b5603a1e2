image: plan_019.pgm
resolution: 0.05
origin:
- -1.1108956846753273
- -1.1321137252898223
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
