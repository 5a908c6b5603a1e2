image: env1_office_t00_radarhd_mapping.pgm
resolution: 0.1
origin:
- -1.344699554457815
- -2.6952457297744696
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
