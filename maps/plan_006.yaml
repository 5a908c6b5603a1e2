image: plan_006.pgm
resolution: 0.05
origin:
- -1.0214500481291324
- -1.1148315879556234
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
