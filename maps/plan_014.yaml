image: plan_014.pgm
resolution: 0.05
origin:
- -1.0554238939127067
- -1.0717024401926798
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
