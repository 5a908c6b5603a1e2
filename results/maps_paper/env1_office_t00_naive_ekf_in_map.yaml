image: env1_office_t00_naive_ekf_in_map.pgm
resolution: 0.1
origin:
- -5.8273107389676095
- -2.69294975143999
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
