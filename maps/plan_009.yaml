image: plan_009.pgm
resolution: 0.05
origin:
- -1.0708841486275533
- -1.249833326917269
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
