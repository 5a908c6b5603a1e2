image: plan_026.pgm
resolution: 0.05
origin:
- -1.2099396787370829
- -1.1077002858884004
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
