image: env2_basement.pgm
resolution: 0.05
origin:
- -1.0579833669358774
- -1.061033383965241
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
