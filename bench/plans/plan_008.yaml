name: plan_008
description: 'generated (offices, seed 3026431988, try 1): 15.6 x 16.8 m, 5 rooms or corridors, 5 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 15.55
    - 0.0
  - - 15.55
    - 16.83
  - - 0.0
    - 16.83
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 0.0
    - 14.8851
  - - 0.4065
    - 14.8851
- material: concrete
  points:
  - - 1.5476
    - 14.8851
  - - 3.7707
    - 14.8851
- material: concrete
  points:
  - - 4.9508
    - 14.8851
  - - 9.0469
    - 14.8851
- material: concrete
  points:
  - - 10.4305
    - 14.8851
  - - 13.4496
    - 14.8851
- material: concrete
  points:
  - - 14.8137
    - 14.8851
  - - 15.55
    - 14.8851
- material: plasterboard
  points:
  - - 3.0722
    - 0.0
  - - 3.0722
    - 14.8851
- material: glass
  points:
  - - 7.3991
    - 0.0
  - - 7.3991
    - 14.8851
- material: glass
  points:
  - - 11.1724
    - 0.0
  - - 11.1724
    - 12.4239
- material: glass
  points:
  - - 11.1724
    - 13.8054
  - - 11.1724
    - 14.8851
boxes:
- material: wood
  center:
  - 2.0882
  - 0.4297
  size:
  - 1.5454
  - 0.7593
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.8912
  - 3.9325
  size:
  - 1.6823
  - 0.7518
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.7927
  - 12.6763
  size:
  - 0.6968
  - 0.4589
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 6.4768
  - 14.541
  size:
  - 0.7049
  - 0.5882
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 5.484
  - 1.5799
  size:
  - 1.4164
  - 0.5247
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 6.1655
  - 8.4086
  size:
  - 0.686
  - 0.419
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.866
  - 6.2709
  size:
  - 1.5329
  - 0.8739
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.9229
  - 11.6844
  size:
  - 1.577
  - 0.8523
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.9324
  - 3.2573
  size:
  - 0.8333
  - 1.0083
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.4862
  - 9.5634
  size:
  - 1.6058
  - 0.7281
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.5282
  - 0.598
  size:
  - 1.0415
  - 1.0959
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.5904
  - 8.1738
  size:
  - 1.0639
  - 0.5707
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 8.9481
  - 3.5652
  size:
  - 1.3724
  - 0.6427
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.7053
  - 6.3467
  size:
  - 1.7581
  - 0.5124
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 13.879
  - 4.7949
  size:
  - 1.3579
  - 0.5952
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 11.5363
  - 0.8861
  size:
  - 1.6721
  - 0.5098
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 13.1027
  - 7.6337
  size:
  - 1.4944
  - 0.7152
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.6923
  - 10.9599
  size:
  - 0.9399
  - 0.904
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 2.0882
  - 1.1593
  rcs_dbsm: -5.459186640464611
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.8912
  - 3.2065
  rcs_dbsm: -6.069298733282001
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.866
  - 5.484
  rcs_dbsm: -6.935488420708314
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.1468
  - 11.6844
  rcs_dbsm: -5.342049305006228
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.2003
  - 9.5634
  rcs_dbsm: -5.59302185028402
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.2768
  - 3.5652
  rcs_dbsm: -4.650860918161741
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.1027
  - 6.9261
  rcs_dbsm: -6.368483089787977
  movable: true
  jitter_m: 0.3
