name: warehouse_000
description: 'generated (warehouse, seed 2083679832, try 0): 21.7 x 9.9 m, 9 rooms or corridors, 1 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 21.74
    - 0.0
  - - 21.74
    - 9.86
  - - 0.0
    - 9.86
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 18.4938
    - 9.86
  - - 18.4938
    - 8.8409
- material: glass
  points:
  - - 18.4938
    - 7.4963
  - - 18.4938
    - 6.6521
- material: glass
  points:
  - - 18.4938
    - 6.6521
  - - 21.74
    - 6.6521
boxes:
- material: metal
  center:
  - 5.0973
  - 2.4433
  size:
  - 6.4035
  - 1.1174
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 13.3964
  - 2.4433
  size:
  - 6.4035
  - 1.1174
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 5.0973
  - 5.7154
  size:
  - 6.4035
  - 0.9187
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 13.3964
  - 5.7154
  size:
  - 6.4035
  - 0.9187
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 20.8972
  - 7.0753
  size:
  - 1.5857
  - 0.4129
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points: []
