image: plan_008.pgm
resolution: 0.05
origin:
- -1.0753276422093654
- -1.2500880416923437
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
