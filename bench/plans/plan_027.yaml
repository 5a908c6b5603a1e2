name: plan_027
description: 'generated (rooms, seed 1205035877, try 1): 17.4 x 12.8 m, 6 rooms or corridors, 7 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 17.44
    - 0.0
- material: glass
  points:
  - - 17.44
    - 0.0
  - - 17.44
    - 12.79
- material: concrete
  points:
  - - 17.44
    - 12.79
  - - 0.0
    - 12.79
- material: concrete
  points:
  - - 0.0
    - 12.79
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 11.5744
    - 0.0
  - - 11.5744
    - 2.9461
- material: plasterboard
  points:
  - - 11.5744
    - 4.1289
  - - 11.5744
    - 7.3278
- material: plasterboard
  points:
  - - 11.5744
    - 8.7168
  - - 11.5744
    - 12.79
- material: plasterboard
  points:
  - - 6.0273
    - 0.0
  - - 6.0273
    - 3.9029
- material: plasterboard
  points:
  - - 6.0273
    - 4.9626
  - - 6.0273
    - 8.8788
- material: plasterboard
  points:
  - - 6.0273
    - 10.1493
  - - 6.0273
    - 12.79
- material: plasterboard
  points:
  - - 0.0
    - 5.1667
  - - 0.8308
    - 5.1667
- material: plasterboard
  points:
  - - 2.1903
    - 5.1667
  - - 6.0273
    - 5.1667
- material: plasterboard
  points:
  - - 11.5744
    - 6.999
  - - 13.4157
    - 6.999
- material: plasterboard
  points:
  - - 14.7722
    - 6.999
  - - 17.44
    - 6.999
- material: metal
  points:
  - - 11.5744
    - 3.7277
  - - 12.8952
    - 3.7277
- material: metal
  points:
  - - 13.9632
    - 3.7277
  - - 17.44
    - 3.7277
boxes:
- material: wood
  center:
  - 5.6314
  - 1.5166
  size:
  - 1.7641
  - 0.6917
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.9407
  - 3.2272
  size:
  - 1.5363
  - 0.8786
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.4251
  - 11.1329
  size:
  - 1.4563
  - 0.7878
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.0847
  - 6.1938
  size:
  - 1.7851
  - 0.703
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.9555
  - 11.8504
  size:
  - 1.7791
  - 0.692
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.8496
  - 0.7307
  size:
  - 1.3615
  - 0.5054
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 10.4508
  - 0.3414
  size:
  - 1.3776
  - 0.5829
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 7.8353
  - 5.9657
  size:
  - 0.9247
  - 1.0997
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.701
  - 2.3586
  size:
  - 1.3937
  - 0.8065
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.7809
  - 8.2623
  size:
  - 0.9532
  - 1.0664
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.2627
  - 0.4792
  size:
  - 1.4006
  - 0.8585
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 17.1601
  - 5.7054
  size:
  - 1.7939
  - 0.4597
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 12.3323
  - 5.565
  size:
  - 1.4157
  - 0.8885
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.25
  - 9.9801
  size:
  - 1.7617
  - 0.7457
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 13.5278
  - 12.4549
  size:
  - 0.8307
  - 0.5702
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.1013
  - 10.8753
  size:
  - 0.8255
  - 0.9538
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 17.44
  - 1.5987
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 17.44
  - 3.1975
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 17.44
  - 4.7962
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 17.44
  - 6.395
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 17.44
  - 7.9938
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 17.44
  - 9.5925
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 17.44
  - 11.1912
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.9355
  - 1.5166
  rcs_dbsm: -5.165509113022611
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.9407
  - 2.4379
  rcs_dbsm: -6.807791567090012
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 3.4251
  - 10.389
  rcs_dbsm: -5.262684588578502
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.0847
  - 6.8954
  rcs_dbsm: -4.147033409466597
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.6515
  - 11.8504
  rcs_dbsm: -6.966133421810366
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.701
  - 1.6054
  rcs_dbsm: -5.75091764725623
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.2627
  - 1.2585
  rcs_dbsm: -4.358622500313256
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.3323
  - 4.7708
  rcs_dbsm: -4.380657881697447
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.25
  - 10.7029
  rcs_dbsm: -6.7100787042086125
  movable: true
  jitter_m: 0.3
