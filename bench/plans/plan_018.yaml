name: plan_018
description: 'generated (hall, seed 3941510019, try 0): 16.4 x 14.5 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 16.35
    - 0.0
- material: glass
  points:
  - - 16.35
    - 0.0
  - - 16.35
    - 14.48
- material: concrete
  points:
  - - 16.35
    - 14.48
  - - 0.0
    - 14.48
- material: concrete
  points:
  - - 0.0
    - 14.48
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 5.8167
    - 11.2314
  - - 9.2098
    - 11.2314
boxes:
- material: concrete
  center:
  - 4.691
  - 4.691
  size:
  - 0.5439
  - 0.5439
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 4.691
  - 9.3819
  size:
  - 0.5439
  - 0.5439
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 9.3819
  - 4.691
  size:
  - 0.5439
  - 0.5439
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 9.3819
  - 9.3819
  size:
  - 0.5439
  - 0.5439
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 2.0036
  - 1.7608
  size:
  - 1.2045
  - 0.8114
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.4592
  - 12.2768
  size:
  - 1.3348
  - 0.4774
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 16.0678
  - 5.2694
  size:
  - 0.7528
  - 0.4644
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.4051
  - 4.4426
  size:
  - 1.5931
  - 0.7101
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.3964
  - 0.3833
  size:
  - 1.3656
  - 0.6666
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.4413
  - 8.5559
  size:
  - 1.7175
  - 0.4252
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 7.8092
  - 14.1436
  size:
  - 1.3138
  - 0.5729
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 14.1123
  - 3.9799
  size:
  - 0.842
  - 0.5854
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 7.3657
  - 0.3729
  size:
  - 1.3581
  - 0.6457
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.3351
  - 0.3439
  size:
  - 0.5793
  - 0.5878
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.4723
  - 6.8084
  size:
  - 1.4572
  - 0.6655
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 1.8158
  - 14.1754
  size:
  - 0.7115
  - 0.5092
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.7309
  - 12.6751
  size:
  - 0.9932
  - 1.1383
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.6241
  - 10.8513
  size:
  - 1.1482
  - 0.9327
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.5852
  - 14.1662
  size:
  - 0.8085
  - 0.5277
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.1612
  - 5.7059
  size:
  - 1.7164
  - 0.6075
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.5796
  - 10.244
  size:
  - 1.4408
  - 0.7915
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.8735
  - 2.3898
  size:
  - 0.8529
  - 0.8952
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.6241
  - 12.6954
  size:
  - 1.1482
  - 0.5203
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 11.7758
  - 11.4652
  size:
  - 1.052
  - 0.571
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 5.706
  - 2.8619
  size:
  - 1.4011
  - 0.4647
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 16.35
  - 1.6089
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.35
  - 3.2178
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.35
  - 4.8267
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.35
  - 6.4356
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.35
  - 8.0444
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.35
  - 9.6533
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.35
  - 11.2622
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.35
  - 12.8711
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 2.7593
  - 1.7608
  rcs_dbsm: -5.128049167750477
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.1101
  - 4.4426
  rcs_dbsm: -4.328802123866451
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.7896
  - 6.8084
  rcs_dbsm: -6.910428430576496
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.1612
  - 6.3597
  rcs_dbsm: -4.952477286359512
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.5796
  - 10.9897
  rcs_dbsm: -5.1786913587968915
  movable: true
  jitter_m: 0.3
