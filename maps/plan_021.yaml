image: plan_021.pgm
resolution: 0.05
origin:
- -1.1468496324810014
- -1.163221758169441
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
