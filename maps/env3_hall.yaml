image: env3_hall.pgm
resolution: 0.05
origin:
- -1.0812197960752492
- -1.0854725922066848
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
