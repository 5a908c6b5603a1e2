image: env1_office_t00_ragnnarok[authors_final]_slam[isam2].pgm
resolution: 0.1
origin:
- -2.348426778837559
- -3.84932576815073
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
