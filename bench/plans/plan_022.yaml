name: plan_022
description: 'generated (rooms, seed 693246976, try 0): 16.0 x 12.1 m, 11 rooms or corridors, 13 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 15.97
    - 0.0
  - - 15.97
    - 12.1
  - - 0.0
    - 12.1
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 8.2769
    - 0.0
  - - 8.2769
    - 2.3458
- material: plasterboard
  points:
  - - 8.2769
    - 3.5369
  - - 8.2769
    - 5.2362
- material: plasterboard
  points:
  - - 8.2769
    - 6.384
  - - 8.2769
    - 12.1
- material: glass
  points:
  - - 0.0
    - 8.1809
  - - 2.9347
    - 8.1809
- material: glass
  points:
  - - 4.01
    - 8.1809
  - - 6.379
    - 8.1809
- material: glass
  points:
  - - 7.4332
    - 8.1809
  - - 8.2769
    - 8.1809
- material: concrete
  points:
  - - 5.2334
    - 0.0
  - - 5.2334
    - 0.373
- material: concrete
  points:
  - - 5.2334
    - 1.5522
  - - 5.2334
    - 2.2691
- material: concrete
  points:
  - - 5.2334
    - 3.5822
  - - 5.2334
    - 8.1809
- material: plasterboard
  points:
  - - 0.0
    - 4.5335
  - - 1.6708
    - 4.5335
- material: plasterboard
  points:
  - - 2.871
    - 4.5335
  - - 5.2334
    - 4.5335
- material: glass
  points:
  - - 5.2334
    - 3.8581
  - - 5.6279
    - 3.8581
- material: glass
  points:
  - - 7.0193
    - 3.8581
  - - 8.2769
    - 3.8581
- material: plasterboard
  points:
  - - 5.059
    - 8.1809
  - - 5.059
    - 9.4692
- material: plasterboard
  points:
  - - 5.059
    - 10.683
  - - 5.059
    - 12.1
- material: plasterboard
  points:
  - - 8.2769
    - 6.7839
  - - 12.1804
    - 6.7839
- material: plasterboard
  points:
  - - 13.4992
    - 6.7839
  - - 15.97
    - 6.7839
- material: plasterboard
  points:
  - - 12.3325
    - 0.0
  - - 12.3325
    - 4.9799
- material: plasterboard
  points:
  - - 12.3325
    - 6.0981
  - - 12.3325
    - 6.7839
- material: plasterboard
  points:
  - - 8.2769
    - 3.7424
  - - 10.851
    - 3.7424
- material: plasterboard
  points:
  - - 11.9383
    - 3.7424
  - - 12.3325
    - 3.7424
- material: concrete
  points:
  - - 12.3325
    - 3.4279
  - - 13.1578
    - 3.4279
- material: concrete
  points:
  - - 14.4601
    - 3.4279
  - - 15.97
    - 3.4279
boxes:
- material: wood
  center:
  - 0.4376
  - 3.0556
  size:
  - 1.3668
  - 0.7752
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.3509
  - 5.0845
  size:
  - 1.0018
  - 1.0633
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.3538
  - 7.0468
  size:
  - 1.6666
  - 0.6076
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 7.7752
  - 0.7684
  size:
  - 1.4367
  - 0.8036
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.2666
  - 10.139
  size:
  - 1.2979
  - 0.8326
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 7.3853
  - 11.4819
  size:
  - 1.1362
  - 1.1114
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.3687
  - 2.1034
  size:
  - 0.7688
  - 0.5826
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.3327
  - 5.9054
  size:
  - 1.6568
  - 0.8401
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 14.2945
  - 0.9024
  size:
  - 1.7049
  - 0.7694
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.6296
  - 5.7247
  size:
  - 1.6057
  - 0.5808
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 15.5055
  - 8.5048
  size:
  - 1.494
  - 0.829
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.0089
  - 9.88
  size:
  - 0.9906
  - 0.8923
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.0214
  - 8.3679
  size:
  - 1.389
  - 0.8524
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.4734
  - 11.7195
  size:
  - 1.6524
  - 0.6611
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 1.1752
  - 3.0556
  rcs_dbsm: -6.317004472703105
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.5003
  - 10.139
  rcs_dbsm: -5.652904233751197
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 11.1028
  - 5.9054
  rcs_dbsm: -5.563460382624628
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.0291
  - 0.9024
  rcs_dbsm: -4.309113720234998
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.0214
  - 7.5917
  rcs_dbsm: -6.385436608034191
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.4734
  - 11.0389
  rcs_dbsm: -5.941051983962225
  movable: true
  jitter_m: 0.3
