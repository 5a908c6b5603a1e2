image: plan_000.pgm
resolution: 0.05
origin:
- -1.0814691257245377
- -1.0920860508417194
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
