image: plan_023.pgm
resolution: 0.05
origin:
- -1.072693701826866
- -1.0915805124094824
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
