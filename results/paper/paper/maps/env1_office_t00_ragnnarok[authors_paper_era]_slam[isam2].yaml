image: env1_office_t00_ragnnarok[authors_paper_era]_slam[isam2].pgm
resolution: 0.1
origin:
- -2.3467804082505794
- -5.148204937984934
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
