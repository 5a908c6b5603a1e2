image: plan_013.pgm
resolution: 0.05
origin:
- -1.051049644350874
- -1.1136626732328123
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
