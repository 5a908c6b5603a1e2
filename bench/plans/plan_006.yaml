name: plan_006
description: 'generated (rooms, seed 2617721224, try 0): 25.4 x 8.8 m, 6 rooms or corridors, 8 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 25.43
    - 0.0
- material: concrete
  points:
  - - 25.43
    - 0.0
  - - 25.43
    - 8.85
- material: concrete
  points:
  - - 25.43
    - 8.85
  - - 0.0
    - 8.85
- material: glass
  points:
  - - 0.0
    - 8.85
  - - 0.0
    - 0.0
- material: metal
  points:
  - - 19.9824
    - 0.0
  - - 19.9824
    - 4.4029
- material: metal
  points:
  - - 19.9824
    - 5.6714
  - - 19.9824
    - 7.0828
- material: metal
  points:
  - - 19.9824
    - 8.3842
  - - 19.9824
    - 8.85
- material: plasterboard
  points:
  - - 11.0428
    - 0.0
  - - 11.0428
    - 2.1422
- material: plasterboard
  points:
  - - 11.0428
    - 3.3372
  - - 11.0428
    - 5.4855
- material: plasterboard
  points:
  - - 11.0428
    - 6.6518
  - - 11.0428
    - 8.85
- material: concrete
  points:
  - - 16.5179
    - 0.0
  - - 16.5179
    - 1.7987
- material: concrete
  points:
  - - 16.5179
    - 2.9445
  - - 16.5179
    - 4.3004
- material: concrete
  points:
  - - 16.5179
    - 5.6134
  - - 16.5179
    - 8.85
- material: concrete
  points:
  - - 11.0428
    - 4.2451
  - - 12.2453
    - 4.2451
- material: concrete
  points:
  - - 13.3872
    - 4.2451
  - - 16.5179
    - 4.2451
- material: glass
  points:
  - - 19.9824
    - 4.5295
  - - 22.2651
    - 4.5295
- material: glass
  points:
  - - 23.4716
    - 4.5295
  - - 25.43
    - 4.5295
boxes:
- material: wood
  center:
  - 5.6388
  - 5.1453
  size:
  - 1.0605
  - 1.1737
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 6.0788
  - 0.2855
  size:
  - 1.3387
  - 0.4709
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 10.6189
  - 0.9812
  size:
  - 0.7479
  - 0.5977
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 5.3031
  - 8.5828
  size:
  - 1.4585
  - 0.4345
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 2.2458
  - 0.4884
  size:
  - 1.5723
  - 0.8768
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.8611
  - 2.3371
  size:
  - 1.532
  - 0.861
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.014
  - 0.419
  size:
  - 1.5531
  - 0.7379
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.2258
  - 6.4788
  size:
  - 1.373
  - 0.7951
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 17.5094
  - 7.3031
  size:
  - 1.883
  - 0.5752
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 18.2571
  - 3.1441
  size:
  - 1.7408
  - 0.6675
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 18.6189
  - 0.2931
  size:
  - 1.6799
  - 0.4862
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 22.466
  - 1.6293
  size:
  - 1.2697
  - 0.4878
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 20.5623
  - 2.8467
  size:
  - 0.9161
  - 1.0598
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.3051
  - 6.9447
  size:
  - 0.8677
  - 1.0407
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 0.0
  - 7.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 5.31
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 3.54
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 1.77
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 13.8611
  - 3.1176
  rcs_dbsm: -4.581910920561655
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.014
  - 1.1379
  rcs_dbsm: -4.9088858404719575
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.9734
  - 6.4788
  rcs_dbsm: -4.1455755444304305
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 17.5733
  - 3.1441
  rcs_dbsm: -6.252643731865193
  movable: true
  jitter_m: 0.3
