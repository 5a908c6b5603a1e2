image: plan_024.pgm
resolution: 0.05
origin:
- -1.1247857367458653
- -1.105462063487181
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
