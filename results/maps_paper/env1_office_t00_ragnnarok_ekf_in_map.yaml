image: env1_office_t00_ragnnarok_ekf_in_map.pgm
resolution: 0.1
origin:
- -2.268101511529794
- 0.35724688554003325
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
