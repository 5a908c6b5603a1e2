image: env1_office_t00_ragnnarok_mapping.pgm
resolution: 0.1
origin:
- -2.255524018376349
- 0.3753552208058979
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
