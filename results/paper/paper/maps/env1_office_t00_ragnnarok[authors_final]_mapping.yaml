image: env1_office_t00_ragnnarok[authors_final]_mapping.pgm
resolution: 0.1
origin:
- -2.929018302952052
- 0.37237154001315353
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
