image: env1_office_t00_oracle_mapping.pgm
resolution: 0.1
origin:
- -1.18430849302676
- -1.7487453985267294
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
