image: env1_office.pgm
resolution: 0.05
origin:
- -1.1076398439406088
- -1.104708076157553
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
