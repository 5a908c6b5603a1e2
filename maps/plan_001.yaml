image: plan_001.pgm
resolution: 0.05
origin:
- -1.1030445921410585
- -1.105170476381022
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
