image: plan_029.pgm
resolution: 0.05
origin:
- -1.0413401554466306
- -1.0706199340208435
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
