image: env1_office_t00_ragnnarok[authors_final]_slam[isam2].pgm
resolution: 0.1
origin:
- -1.1072155396176333
- -1.2292793961387405
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
