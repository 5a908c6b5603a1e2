image: env1_office_t00_naive_mapping.pgm
resolution: 0.1
origin:
- -5.66937296672509
- -7.396264387427692
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
