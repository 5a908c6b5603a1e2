image: plan_010.pgm
resolution: 0.05
origin:
- -1.0822298865753144
- -1.1060586877608678
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
