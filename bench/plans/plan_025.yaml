name: plan_025
description: 'generated (hall, seed 3634855938, try 0): 23.6 x 16.6 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 23.55
    - 0.0
  - - 23.55
    - 16.57
  - - 0.0
    - 16.57
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 7.273
    - 10.0324
  - - 9.7037
    - 10.0324
- material: concrete
  points:
  - - 14.0425
    - 2.8399
  - - 16.2561
    - 2.8399
boxes:
- material: concrete
  center:
  - 6.035
  - 6.035
  size:
  - 0.4086
  - 0.4086
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 6.035
  - 12.0699
  size:
  - 0.4086
  - 0.4086
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 12.0699
  - 6.035
  size:
  - 0.4086
  - 0.4086
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 12.0699
  - 12.0699
  size:
  - 0.4086
  - 0.4086
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 18.1049
  - 6.035
  size:
  - 0.4086
  - 0.4086
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 18.1049
  - 12.0699
  size:
  - 0.4086
  - 0.4086
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 3.0491
  - 10.0603
  size:
  - 1.6283
  - 0.7963
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.024
  - 7.5305
  size:
  - 1.474
  - 0.6259
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.7683
  - 15.6942
  size:
  - 1.6516
  - 0.7092
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 22.5383
  - 1.4063
  size:
  - 1.9233
  - 0.594
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 22.7474
  - 12.3448
  size:
  - 1.5052
  - 0.6429
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 22.8586
  - 8.7075
  size:
  - 1.2827
  - 0.7593
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.8095
  - 11.9591
  size:
  - 1.519
  - 0.5281
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 10.114
  - 12.9129
  size:
  - 0.9148
  - 1.1375
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.3447
  - 5.742
  size:
  - 1.2071
  - 0.5893
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 9.6601
  - 16.1286
  size:
  - 0.7828
  - 0.4532
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 17.9385
  - 1.0336
  size:
  - 1.9671
  - 0.4767
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 21.719
  - 16.2276
  size:
  - 0.6378
  - 0.5849
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 22.8457
  - 5.8386
  size:
  - 1.3086
  - 0.8764
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.1171
  - 0.368
  size:
  - 1.5312
  - 0.6361
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 18.6218
  - 9.315
  size:
  - 0.8265
  - 1.1404
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.8488
  - 0.4052
  size:
  - 1.7634
  - 0.7104
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.2738
  - 0.4634
  size:
  - 0.8268
  - 0.5611
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.3976
  - 15.7941
  size:
  - 1.4519
  - 0.6794
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.8302
  - 0.9016
  size:
  - 1.7032
  - 0.7685
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.4597
  - 15.9109
  size:
  - 1.2183
  - 0.6139
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 19.6908
  - 2.6855
  size:
  - 0.5954
  - 0.4101
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.0653
  - 16.118
  size:
  - 1.4244
  - 0.8041
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 6.1428
  - 16.248
  size:
  - 0.5176
  - 0.5441
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.5695
  - 1.9166
  size:
  - 0.8149
  - 0.8641
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 22.7041
  - 4.0392
  size:
  - 1.5917
  - 0.5316
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 3.0491
  - 9.3121
  rcs_dbsm: -4.488195018766878
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.024
  - 6.8676
  rcs_dbsm: -6.33953818959028
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.4729
  - 15.6942
  rcs_dbsm: -4.63942959925837
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 22.7474
  - 13.0163
  rcs_dbsm: -6.975516826897384
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 22.8586
  - 7.9779
  rcs_dbsm: -5.352696346660817
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 22.8457
  - 6.6268
  rcs_dbsm: -4.126211108533356
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.8488
  - 1.1104
  rcs_dbsm: -6.457531854414727
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.0873
  - 15.7941
  rcs_dbsm: -5.37385019697621
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.096
  - 0.9016
  rcs_dbsm: -5.350672504163727
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.8028
  - 15.9109
  rcs_dbsm: -6.352969601756655
  movable: true
  jitter_m: 0.3
