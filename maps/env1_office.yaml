image: env1_office.pgm
resolution: 0.05
origin:
- -1.0765352596625481
- -1.0760814117337998
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
