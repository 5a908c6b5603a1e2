image: env3_hall.pgm
resolution: 0.05
origin:
- -1.0857434265744388
- -1.0806920797271697
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
