name: warehouse_001
description: 'generated (warehouse, seed 369571992, try 0): 23.3 x 10.9 m, 11 rooms or corridors, 1 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 23.32
    - 0.0
  - - 23.32
    - 10.88
  - - 0.0
    - 10.88
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 20.1174
    - 10.88
  - - 20.1174
    - 9.703
- material: glass
  points:
  - - 20.1174
    - 8.3215
  - - 20.1174
    - 7.345
- material: glass
  points:
  - - 20.1174
    - 7.345
  - - 23.32
    - 7.345
boxes:
- material: metal
  center:
  - 5.5721
  - 2.7337
  size:
  - 6.8021
  - 0.9307
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 14.5453
  - 2.7337
  size:
  - 6.8021
  - 0.9307
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 5.5721
  - 5.5123
  size:
  - 6.8021
  - 0.9182
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 14.5453
  - 5.5123
  size:
  - 6.8021
  - 0.9182
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 5.5721
  - 8.5257
  size:
  - 6.8021
  - 1.0042
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 14.5453
  - 8.5257
  size:
  - 6.8021
  - 1.0042
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 22.9249
  - 9.8474
  size:
  - 1.3356
  - 0.6903
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 22.2297
  - 9.8474
  rcs_dbsm: -5.534460974633776
  movable: true
  jitter_m: 0.3
