image: plan_025.pgm
resolution: 0.05
origin:
- -1.1114429786128923
- -1.2044880658684618
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
