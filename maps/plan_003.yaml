image: plan_003.pgm
resolution: 0.05
origin:
- -1.0459140752098843
- -1.1611279365536618
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
