image: plan_007.pgm
resolution: 0.05
origin:
- -1.0844776865069292
- -1.0817607140598966
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
