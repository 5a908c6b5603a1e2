image: env1_office_t00_ragnnarok_velocity_mapping.pgm
resolution: 0.1
origin:
- -5.618565975861154
- -5.140606150331074
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
