name: plan_003
description: 'generated (offices, seed 2613022947, try 1): 14.6 x 14.9 m, 8 rooms or corridors, 7 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 14.61
    - 0.0
- material: concrete
  points:
  - - 14.61
    - 0.0
  - - 14.61
    - 14.93
- material: glass
  points:
  - - 14.61
    - 14.93
  - - 0.0
    - 14.93
- material: concrete
  points:
  - - 0.0
    - 14.93
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 0.0
    - 5.8458
  - - 0.6522
    - 5.8458
- material: glass
  points:
  - - 1.7464
    - 5.8458
  - - 5.3272
    - 5.8458
- material: glass
  points:
  - - 6.673
    - 5.8458
  - - 8.9551
    - 5.8458
- material: glass
  points:
  - - 10.024
    - 5.8458
  - - 11.2273
    - 5.8458
- material: glass
  points:
  - - 12.5498
    - 5.8458
  - - 14.61
    - 5.8458
- material: glass
  points:
  - - 4.0768
    - 0.0
  - - 4.0768
    - 5.8458
- material: metal
  points:
  - - 7.3732
    - 0.0
  - - 7.3732
    - 5.8458
- material: glass
  points:
  - - 10.5529
    - 0.0
  - - 10.5529
    - 5.8458
- material: plasterboard
  points:
  - - 0.0
    - 7.5791
  - - 0.9141
    - 7.5791
- material: plasterboard
  points:
  - - 1.943
    - 7.5791
  - - 8.0599
    - 7.5791
- material: plasterboard
  points:
  - - 9.359
    - 7.5791
  - - 12.5092
    - 7.5791
- material: plasterboard
  points:
  - - 13.9039
    - 7.5791
  - - 14.61
    - 7.5791
- material: plasterboard
  points:
  - - 6.8919
    - 7.5791
  - - 6.8919
    - 14.93
- material: glass
  points:
  - - 9.9422
    - 7.5791
  - - 9.9422
    - 14.93
boxes:
- material: wood
  center:
  - 2.4208
  - 2.3023
  size:
  - 1.009
  - 0.8347
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.3677
  - 1.4669
  size:
  - 1.5211
  - 0.6353
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.5977
  - 0.8879
  size:
  - 1.6759
  - 0.7135
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.435
  - 4.1678
  size:
  - 1.799
  - 0.6166
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.9275
  - 1.9178
  size:
  - 0.6906
  - 0.4781
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.2031
  - 2.0789
  size:
  - 1.7834
  - 0.648
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.8338
  - 1.5322
  size:
  - 1.3867
  - 0.4618
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 4.9255
  - 8.4547
  size:
  - 1.6512
  - 0.5945
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 6.1517
  - 10.9719
  size:
  - 1.3804
  - 0.855
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.4656
  - 12.6543
  size:
  - 1.5406
  - 0.6245
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.7804
  - 14.4488
  size:
  - 1.786
  - 0.8624
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.8577
  - 9.7205
  size:
  - 1.6824
  - 0.4546
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 8.7269
  - 13.0649
  size:
  - 1.5194
  - 0.48
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 9.3266
  - 9.6446
  size:
  - 0.8875
  - 1.1313
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.3797
  - 11.218
  size:
  - 0.9622
  - 1.183
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 12.9867
  - 14.93
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 11.3633
  - 14.93
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 9.74
  - 14.93
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 8.1167
  - 14.93
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 6.4933
  - 14.93
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.87
  - 14.93
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 3.2467
  - 14.93
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 1.6233
  - 14.93
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 1.0353
  - 1.4669
  rcs_dbsm: -6.969130149722548
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.8909
  - 0.8879
  rcs_dbsm: -6.321436074256306
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.0933
  - 4.1678
  rcs_dbsm: -6.149979815536417
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.5291
  - 2.0789
  rcs_dbsm: -4.932108233132008
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.1517
  - 10.1944
  rcs_dbsm: -6.952140884025426
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.1279
  - 12.6543
  rcs_dbsm: -6.867818424214184
  movable: true
  jitter_m: 0.3
