image: plan_011.pgm
resolution: 0.05
origin:
- -1.1108749677327783
- -1.0731336804593905
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
