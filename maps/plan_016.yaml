image: plan_016.pgm
resolution: 0.05
origin:
- -1.0408470691388985
- -1.0919157201690748
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
