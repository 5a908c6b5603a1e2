name: plan_001
description: 'generated (hall, seed 3964924996, try 3): 14.3 x 9.4 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 14.27
    - 0.0
- material: glass
  points:
  - - 14.27
    - 0.0
  - - 14.27
    - 9.41
- material: concrete
  points:
  - - 14.27
    - 9.41
  - - 0.0
    - 9.41
- material: concrete
  points:
  - - 0.0
    - 9.41
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 8.6093
    - 4.6429
  - - 8.6093
    - 8.9754
boxes:
- material: concrete
  center:
  - 5.3933
  - 5.3933
  size:
  - 0.4939
  - 0.4939
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 10.7865
  - 5.3933
  size:
  - 0.4939
  - 0.4939
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 0.9568
  - 0.4091
  size:
  - 1.5525
  - 0.7183
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 13.941
  - 8.5431
  size:
  - 1.3469
  - 0.5581
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 0.7611
  - 7.4768
  size:
  - 1.4221
  - 0.8612
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.3357
  - 4.5975
  size:
  - 0.896
  - 0.5713
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.8694
  - 9.1564
  size:
  - 1.6475
  - 0.4072
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 13.6463
  - 1.0399
  size:
  - 1.0414
  - 1.1473
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.9894
  - 9.1152
  size:
  - 1.972
  - 0.4896
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 13.6253
  - 3.7003
  size:
  - 1.1894
  - 1.0013
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.6937
  - 3.9315
  size:
  - 1.6787
  - 0.6662
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 4.4547
  - 3.6174
  size:
  - 0.8191
  - 0.5706
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.3407
  - 4.1087
  size:
  - 1.9652
  - 0.4701
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 11.499
  - 0.4733
  size:
  - 1.1513
  - 0.8465
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.424
  - 0.9026
  size:
  - 1.7051
  - 0.668
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.4675
  - 2.7957
  size:
  - 0.8674
  - 1.1382
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 5.2853
  - 9.0848
  size:
  - 0.5505
  - 0.4213
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 14.27
  - 1.5683
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 14.27
  - 3.1367
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 14.27
  - 4.705
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 14.27
  - 6.2733
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 14.27
  - 7.8417
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.9568
  - 1.1183
  rcs_dbsm: -5.203336536611302
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.7611
  - 6.6962
  rcs_dbsm: -6.941677713592619
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.0105
  - 3.9315
  rcs_dbsm: -4.217455718723649
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.108
  - 0.9026
  rcs_dbsm: -5.782760723433166
  movable: true
  jitter_m: 0.3
