image: env1_office_t00_radarhd_mapping.pgm
resolution: 0.1
origin:
- -1.3555126249829295
- -2.6952457297744696
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
