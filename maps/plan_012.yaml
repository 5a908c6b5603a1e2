image: plan_012.pgm
resolution: 0.05
origin:
- -1.161569733321333
- -1.112298033922352
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
