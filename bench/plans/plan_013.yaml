name: plan_013
description: 'generated (hall, seed 2807452510, try 2): 28.9 x 8.1 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 28.94
    - 0.0
- material: concrete
  points:
  - - 28.94
    - 0.0
  - - 28.94
    - 8.07
- material: glass
  points:
  - - 28.94
    - 8.07
  - - 0.0
    - 8.07
- material: concrete
  points:
  - - 0.0
    - 8.07
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 6.633
    - 3.0499
  - - 10.4144
    - 3.0499
- material: plasterboard
  points:
  - - 0.3141
    - 3.4146
  - - 4.9289
    - 3.4146
- material: metal
  points:
  - - 16.5475
    - 2.271
  - - 16.5475
    - 5.3987
boxes:
- material: concrete
  center:
  - 5.2768
  - 5.2768
  size:
  - 0.4289
  - 0.4289
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 10.5536
  - 5.2768
  size:
  - 0.4289
  - 0.4289
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 15.8304
  - 5.2768
  size:
  - 0.4289
  - 0.4289
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 21.1072
  - 5.2768
  size:
  - 0.4289
  - 0.4289
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 1.4088
  - 6.3335
  size:
  - 1.3598
  - 0.8496
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 28.3731
  - 3.9638
  size:
  - 1.0338
  - 1.1936
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 28.24
  - 0.4901
  size:
  - 1.3
  - 0.7533
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.9372
  - 7.6975
  size:
  - 1.3319
  - 0.6451
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 24.0558
  - 6.24
  size:
  - 1.3507
  - 0.8245
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 18.3683
  - 5.6279
  size:
  - 0.7919
  - 0.4395
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.8937
  - 3.0126
  size:
  - 1.6875
  - 0.5152
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 24.7587
  - 3.615
  size:
  - 1.3637
  - 0.7191
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.9988
  - 0.4394
  size:
  - 1.668
  - 0.7788
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 21.5043
  - 7.3088
  size:
  - 1.4225
  - 0.8615
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.3372
  - 2.3605
  size:
  - 1.1173
  - 0.9584
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.6836
  - 5.7056
  size:
  - 0.625
  - 0.5947
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 27.983
  - 7.5925
  size:
  - 0.855
  - 1.0475
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 18.6891
  - 7.5815
  size:
  - 0.877
  - 0.4394
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.2964
  - 0.8489
  size:
  - 1.2137
  - 0.4928
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 2.4094
  - 0.9408
  size:
  - 1.7815
  - 0.4184
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 25.8352
  - 1.6384
  size:
  - 1.6006
  - 0.7254
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 14.3332
  - 0.338
  size:
  - 1.6765
  - 0.5759
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 6.8958
  - 0.5635
  size:
  - 1.027
  - 1.1065
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.0221
  - 5.9896
  size:
  - 1.4817
  - 0.6426
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 12.5762
  - 3.0596
  size:
  - 1.3997
  - 0.46
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 12.8607
  - 7.5398
  size:
  - 1.1362
  - 0.9604
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 27.4168
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.8937
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 24.3705
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 22.8474
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 21.3242
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 19.8011
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 18.2779
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.7547
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 15.2316
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 13.7084
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 12.1853
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 10.6621
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 9.1389
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 7.6158
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 6.0926
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.5695
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 3.0463
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 1.5232
  - 8.07
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 2.1836
  - 6.3335
  rcs_dbsm: -4.4961371270663815
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.9372
  - 7.0249
  rcs_dbsm: -4.078281744830461
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.818
  - 6.24
  rcs_dbsm: -5.421794507174623
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.7587
  - 2.9054
  rcs_dbsm: -5.253730640698421
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 20.7236
  - 7.3088
  rcs_dbsm: -5.2556997401780805
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 25.8352
  - 2.3511
  rcs_dbsm: -5.151884280394507
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.3508
  - 5.9896
  rcs_dbsm: -6.757169477680272
  movable: true
  jitter_m: 0.3
