name: warehouse_002
description: 'generated (warehouse, seed 1009178997, try 0): 26.6 x 13.2 m, 11 rooms or corridors, 1 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 26.65
    - 0.0
  - - 26.65
    - 13.24
  - - 0.0
    - 13.24
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 22.5175
    - 13.24
  - - 22.5175
    - 11.015
- material: glass
  points:
  - - 22.5175
    - 9.969
  - - 22.5175
    - 9.3723
- material: glass
  points:
  - - 22.5175
    - 9.3723
  - - 26.65
    - 9.3723
boxes:
- material: metal
  center:
  - 6.2392
  - 2.9797
  size:
  - 7.5996
  - 1.0261
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 16.2783
  - 2.9797
  size:
  - 7.5996
  - 1.0261
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 6.2392
  - 5.8155
  size:
  - 7.5996
  - 0.9319
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 16.2783
  - 5.8155
  size:
  - 7.5996
  - 0.9319
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 6.2392
  - 9.3071
  size:
  - 7.5996
  - 1.1515
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 16.2783
  - 9.3071
  size:
  - 7.5996
  - 1.1515
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 24.5932
  - 9.637
  size:
  - 0.767
  - 0.4294
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 24.6726
  - 12.8645
  size:
  - 1.6174
  - 0.6511
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points: []
