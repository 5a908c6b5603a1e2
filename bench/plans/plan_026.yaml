name: plan_026
description: 'generated (hall, seed 782541189, try 4): 13.5 x 17.9 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 13.52
    - 0.0
- material: concrete
  points:
  - - 13.52
    - 0.0
  - - 13.52
    - 17.88
- material: concrete
  points:
  - - 13.52
    - 17.88
  - - 0.0
    - 17.88
- material: glass
  points:
  - - 0.0
    - 17.88
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 7.3684
    - 8.2668
  - - 7.3684
    - 12.9808
- material: glass
  points:
  - - 9.129
    - 6.3175
  - - 9.129
    - 8.6994
- material: concrete
  points:
  - - 5.9219
    - 1.1195
  - - 5.9219
    - 5.5665
boxes:
- material: concrete
  center:
  - 5.4918
  - 5.4918
  size:
  - 0.5733
  - 0.5733
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 5.4918
  - 10.9835
  size:
  - 0.5733
  - 0.5733
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 12.8643
  - 1.7794
  size:
  - 1.2114
  - 0.8874
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.4631
  - 14.1876
  size:
  - 1.7409
  - 0.8263
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.2696
  - 8.0712
  size:
  - 0.7763
  - 0.4392
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.0561
  - 4.5911
  size:
  - 1.4731
  - 0.8277
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.4687
  - 10.6396
  size:
  - 1.4577
  - 0.8375
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.2708
  - 0.4972
  size:
  - 1.7037
  - 0.8944
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.9488
  - 17.5596
  size:
  - 0.5575
  - 0.5408
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.0452
  - 17.4169
  size:
  - 1.0326
  - 0.8262
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.802
  - 3.4231
  size:
  - 1.5039
  - 0.8381
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.2594
  - 0.4955
  size:
  - 1.6038
  - 0.891
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.0473
  - 9.2276
  size:
  - 1.6981
  - 0.8455
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.8758
  - 17.6209
  size:
  - 1.9475
  - 0.4182
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 1.1696
  - 0.36
  size:
  - 1.234
  - 0.6201
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 4.1519
  - 17.5759
  size:
  - 1.306
  - 0.5082
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 11.3345
  - 5.037
  size:
  - 1.4167
  - 0.6492
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.4177
  - 3.2574
  size:
  - 1.4998
  - 0.7966
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.4729
  - 5.747
  size:
  - 0.8457
  - 1.1569
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 0.0
  - 16.2545
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 14.6291
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 13.0036
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 11.3782
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 9.7527
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 8.1273
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 6.5018
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 4.8764
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 3.2509
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.0
  - 1.6255
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 12.8643
  - 2.5731
  rcs_dbsm: -6.434213260115835
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.2923
  - 4.5911
  rcs_dbsm: -6.560299856394375
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.802
  - 4.1922
  rcs_dbsm: -4.328737058000247
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.1696
  - 1.0201
  rcs_dbsm: -6.647535154070867
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.6599
  - 5.037
  rcs_dbsm: -5.940967638537011
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 3.4177
  - 2.5091
  rcs_dbsm: -4.904850866185075
  movable: true
  jitter_m: 0.3
