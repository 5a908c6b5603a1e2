image: env1_office_t00_ragnnarok[authors_final]_slam[isam2].pgm
resolution: 0.1
origin:
- -2.9334371635584087
- 0.10829262381093763
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
