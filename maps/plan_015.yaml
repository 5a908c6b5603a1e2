image: plan_015.pgm
resolution: 0.05
origin:
- -1.113199821177
- -1.0942167376784138
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
