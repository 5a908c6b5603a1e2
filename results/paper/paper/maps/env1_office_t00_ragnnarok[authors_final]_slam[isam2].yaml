image: env1_office_t00_ragnnarok[authors_final]_slam[isam2].pgm
resolution: 0.1
origin:
- -2.352721116661577
- -5.072818620375997
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
