image: plan_004.pgm
resolution: 0.05
origin:
- -1.0669854292780734
- -1.172866302314839
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
