image: env1_office_t00_ragnnarok_mapping.pgm
resolution: 0.1
origin:
- -2.33462002228437
- -3.727745428657263
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
