image: plan_028.pgm
resolution: 0.05
origin:
- -1.0992216341692806
- -1.0783080116324228
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
