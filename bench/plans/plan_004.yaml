name: plan_004
description: 'generated (rooms, seed 1874364848, try 0): 26.5 x 10.4 m, 12 rooms or corridors, 15 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 26.52
    - 0.0
  - - 26.52
    - 10.38
  - - 0.0
    - 10.38
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 14.3729
    - 0.0
  - - 14.3729
    - 1.1732
- material: concrete
  points:
  - - 14.3729
    - 2.4926
  - - 14.3729
    - 6.7102
- material: concrete
  points:
  - - 14.3729
    - 8.0401
  - - 14.3729
    - 10.38
- material: concrete
  points:
  - - 7.6284
    - 0.0
  - - 7.6284
    - 4.4532
- material: concrete
  points:
  - - 7.6284
    - 5.7315
  - - 7.6284
    - 7.5889
- material: concrete
  points:
  - - 7.6284
    - 8.6215
  - - 7.6284
    - 10.38
- material: glass
  points:
  - - 0.0
    - 3.5366
  - - 5.0951
    - 3.5366
- material: glass
  points:
  - - 6.421
    - 3.5366
  - - 7.6284
    - 3.5366
- material: concrete
  points:
  - - 3.074
    - 3.5366
  - - 3.074
    - 6.089
- material: concrete
  points:
  - - 3.074
    - 7.31
  - - 3.074
    - 10.38
- material: plasterboard
  points:
  - - 3.074
    - 7.2309
  - - 4.0381
    - 7.2309
- material: plasterboard
  points:
  - - 5.1682
    - 7.2309
  - - 7.6284
    - 7.2309
- material: glass
  points:
  - - 7.6284
    - 3.0509
  - - 11.6661
    - 3.0509
- material: glass
  points:
  - - 12.8457
    - 3.0509
  - - 14.3729
    - 3.0509
- material: metal
  points:
  - - 10.6727
    - 0.0
  - - 10.6727
    - 1.2234
- material: metal
  points:
  - - 10.6727
    - 2.5453
  - - 10.6727
    - 3.0509
- material: glass
  points:
  - - 22.6961
    - 0.0
  - - 22.6961
    - 1.2596
- material: glass
  points:
  - - 22.6961
    - 2.5134
  - - 22.6961
    - 6.7843
- material: glass
  points:
  - - 22.6961
    - 8.0019
  - - 22.6961
    - 10.38
- material: glass
  points:
  - - 14.3729
    - 5.2534
  - - 15.9081
    - 5.2534
- material: glass
  points:
  - - 17.025
    - 5.2534
  - - 20.3439
    - 5.2534
- material: glass
  points:
  - - 21.7188
    - 5.2534
  - - 22.6961
    - 5.2534
- material: glass
  points:
  - - 18.7339
    - 0.0
  - - 18.7339
    - 3.0388
- material: glass
  points:
  - - 18.7339
    - 4.1915
  - - 18.7339
    - 5.2534
- material: concrete
  points:
  - - 17.6585
    - 5.2534
  - - 17.6585
    - 7.216
- material: concrete
  points:
  - - 17.6585
    - 8.6085
  - - 17.6585
    - 10.38
boxes:
- material: metal
  center:
  - 1.5585
  - 2.1405
  size:
  - 0.7421
  - 0.5118
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.3777
  - 1.646
  size:
  - 1.4232
  - 0.8704
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.5633
  - 7.8813
  size:
  - 1.0339
  - 1.0266
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.5606
  - 4.8158
  size:
  - 0.9285
  - 1.0213
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.3876
  - 4.2974
  size:
  - 0.8828
  - 0.5272
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.543
  - 8.911
  size:
  - 1.5283
  - 0.7647
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.4613
  - 0.2878
  size:
  - 1.9749
  - 0.4756
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 10.9591
  - 6.9395
  size:
  - 1.7362
  - 0.7482
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 13.8918
  - 9.9631
  size:
  - 0.8623
  - 0.4842
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.6819
  - 3.7295
  size:
  - 1.2573
  - 0.8344
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.7443
  - 5.5023
  size:
  - 0.9037
  - 1.1573
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 16.7834
  - 1.8818
  size:
  - 1.593
  - 0.8849
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.8897
  - 1.0189
  size:
  - 1.9377
  - 0.5844
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 20.342
  - 3.5168
  size:
  - 0.8284
  - 0.4052
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 16.7723
  - 9.9679
  size:
  - 1.3267
  - 0.7242
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 21.8629
  - 9.8698
  size:
  - 1.5665
  - 0.862
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.9404
  - 7.4727
  size:
  - 1.6337
  - 0.7004
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 24.6635
  - 3.4267
  size:
  - 0.9188
  - 1.0156
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 25.1606
  - 6.0957
  size:
  - 1.3972
  - 0.6743
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 24.5392
  - 9.9553
  size:
  - 1.6566
  - 0.7494
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 23.6361
  - 0.2547
  size:
  - 0.779
  - 0.4095
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 5.3777
  - 0.8608
  rcs_dbsm: -6.6785703178324605
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.543
  - 8.1786
  rcs_dbsm: -6.846284426311728
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 11.6832
  - 6.9395
  rcs_dbsm: -6.146072894490882
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.9147
  - 3.7295
  rcs_dbsm: -6.591403279515905
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 17.5759
  - 1.8818
  rcs_dbsm: -4.897962983473091
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 19.2402
  - 7.4727
  rcs_dbsm: -4.407074373856606
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 25.8477
  - 6.0957
  rcs_dbsm: -4.71490360583645
  movable: true
  jitter_m: 0.3
