image: plan_022.pgm
resolution: 0.05
origin:
- -1.1004166843850491
- -1.098506902272507
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
