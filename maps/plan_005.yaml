image: plan_005.pgm
resolution: 0.05
origin:
- -1.1142608361460677
- -1.3086599232577782
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
