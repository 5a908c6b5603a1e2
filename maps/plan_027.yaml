image: plan_027.pgm
resolution: 0.05
origin:
- -1.05980428744299
- -1.0582501140231138
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
