image: plan_017.pgm
resolution: 0.05
origin:
- -1.1273477880625258
- -1.1473431534416552
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
