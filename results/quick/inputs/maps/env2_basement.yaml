image: env2_basement.pgm
resolution: 0.05
origin:
- -1.1295882370445511
- -1.0679873334310006
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
