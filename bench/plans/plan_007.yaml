name: plan_007
description: 'generated (rooms, seed 1369798745, try 3): 16.1 x 10.9 m, 6 rooms or corridors, 7 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 16.12
    - 0.0
  - - 16.12
    - 10.93
  - - 0.0
    - 10.93
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 10.414
    - 0.0
  - - 10.414
    - 5.9227
- material: concrete
  points:
  - - 10.414
    - 7.0745
  - - 10.414
    - 8.8095
- material: concrete
  points:
  - - 10.414
    - 10.0379
  - - 10.414
    - 10.93
- material: plasterboard
  points:
  - - 0.0
    - 7.1623
  - - 1.731
    - 7.1623
- material: plasterboard
  points:
  - - 3.094
    - 7.1623
  - - 4.4154
    - 7.1623
- material: plasterboard
  points:
  - - 5.6614
    - 7.1623
  - - 10.414
    - 7.1623
- material: concrete
  points:
  - - 3.1008
    - 7.1623
  - - 3.1008
    - 8.9464
- material: concrete
  points:
  - - 3.1008
    - 10.2512
  - - 3.1008
    - 10.93
- material: glass
  points:
  - - 7.0037
    - 7.1623
  - - 7.0037
    - 8.6191
- material: glass
  points:
  - - 7.0037
    - 9.6306
  - - 7.0037
    - 10.93
- material: plasterboard
  points:
  - - 10.414
    - 5.4497
  - - 12.8087
    - 5.4497
- material: plasterboard
  points:
  - - 14.1793
    - 5.4497
  - - 16.12
    - 5.4497
boxes:
- material: wood
  center:
  - 7.284
  - 3.8788
  size:
  - 1.3576
  - 0.8143
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.3403
  - 3.5679
  size:
  - 0.827
  - 0.5562
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.8926
  - 0.7306
  size:
  - 1.3611
  - 0.7866
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 7.3645
  - 6.7527
  size:
  - 1.5965
  - 0.7192
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.1371
  - 3.4476
  size:
  - 1.6846
  - 0.8265
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.8267
  - 9.489
  size:
  - 1.5533
  - 0.6645
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 5.1781
  - 10.6294
  size:
  - 1.5181
  - 0.5011
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 15.43
  - 0.2838
  size:
  - 0.7254
  - 0.4677
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.8963
  - 0.8471
  size:
  - 1.5943
  - 0.5554
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 13.2324
  - 9.0265
  size:
  - 0.5757
  - 0.4843
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.8267
  - 7.1706
  size:
  - 1.3062
  - 0.4866
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 7.284
  - 4.6359
  rcs_dbsm: -6.285334522194421
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 3.6359
  - 0.7306
  rcs_dbsm: -4.222943309299687
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.3738
  - 3.4476
  rcs_dbsm: -5.373435315527068
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.8267
  - 10.1713
  rcs_dbsm: -4.189110069297025
  movable: true
  jitter_m: 0.3
