name: warehouse_003
description: 'generated (warehouse, seed 3466196061, try 0): 22.3 x 10.0 m, 6 rooms or corridors, 1 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 22.33
    - 0.0
  - - 22.33
    - 9.97
  - - 0.0
    - 9.97
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 18.8225
    - 9.97
  - - 18.8225
    - 9.3084
- material: glass
  points:
  - - 18.8225
    - 8.0258
  - - 18.8225
    - 6.918
- material: glass
  points:
  - - 18.8225
    - 6.918
  - - 22.33
    - 6.918
boxes:
- material: metal
  center:
  - 9.4113
  - 2.2955
  size:
  - 13.9416
  - 0.8659
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 9.4113
  - 5.0812
  size:
  - 13.9416
  - 0.8673
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points: []
