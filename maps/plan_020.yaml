image: plan_020.pgm
resolution: 0.05
origin:
- -1.0895978435074563
- -1.1006022270604223
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
