image: plan_018.pgm
resolution: 0.05
origin:
- -1.0887528818894694
- -1.176194622610096
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
