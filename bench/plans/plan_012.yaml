name: plan_012
description: 'generated (offices, seed 3997073654, try 0): 23.5 x 12.7 m, 11 rooms or corridors, 13 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 23.54
    - 0.0
  - - 23.54
    - 12.69
  - - 0.0
    - 12.69
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 0.0
    - 3.5677
  - - 0.5414
    - 3.5677
- material: concrete
  points:
  - - 1.5728
    - 3.5677
  - - 6.4719
    - 3.5677
- material: concrete
  points:
  - - 7.8051
    - 3.5677
  - - 9.3076
    - 3.5677
- material: concrete
  points:
  - - 10.7057
    - 3.5677
  - - 16.6525
    - 3.5677
- material: concrete
  points:
  - - 17.9009
    - 3.5677
  - - 20.8768
    - 3.5677
- material: concrete
  points:
  - - 22.0701
    - 3.5677
  - - 23.54
    - 3.5677
- material: concrete
  points:
  - - 3.2569
    - 0.0
  - - 3.2569
    - 3.5677
- material: metal
  points:
  - - 8.5456
    - 0.0
  - - 8.5456
    - 3.5677
- material: concrete
  points:
  - - 14.5115
    - 0.0
  - - 14.5115
    - 3.5677
- material: plasterboard
  points:
  - - 18.4964
    - 0.0
  - - 18.4964
    - 1.2433
- material: plasterboard
  points:
  - - 18.4964
    - 2.4143
  - - 18.4964
    - 3.5677
- material: glass
  points:
  - - 0.0
    - 6.455
  - - 1.2214
    - 6.455
- material: glass
  points:
  - - 2.4864
    - 6.455
  - - 9.7456
    - 6.455
- material: glass
  points:
  - - 11.0437
    - 6.455
  - - 12.903
    - 6.455
- material: glass
  points:
  - - 13.9683
    - 6.455
  - - 16.6107
    - 6.455
- material: glass
  points:
  - - 17.8565
    - 6.455
  - - 20.8353
    - 6.455
- material: glass
  points:
  - - 21.8964
    - 6.455
  - - 23.54
    - 6.455
- material: glass
  points:
  - - 6.4234
    - 6.455
  - - 6.4234
    - 9.991
- material: glass
  points:
  - - 6.4234
    - 11.1232
  - - 6.4234
    - 12.69
- material: metal
  points:
  - - 11.5071
    - 6.455
  - - 11.5071
    - 12.69
- material: metal
  points:
  - - 15.0392
    - 6.455
  - - 15.0392
    - 12.69
- material: glass
  points:
  - - 19.1259
    - 6.455
  - - 19.1259
    - 6.9901
- material: glass
  points:
  - - 19.1259
    - 8.2127
  - - 19.1259
    - 12.69
boxes:
- material: metal
  center:
  - 1.958
  - 0.2823
  size:
  - 1.7545
  - 0.4646
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 4.7709
  - 0.353
  size:
  - 1.3159
  - 0.606
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.1294
  - 3.1934
  size:
  - 1.6236
  - 0.6486
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 12.9301
  - 1.545
  size:
  - 1.1655
  - 0.5091
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 10.7711
  - 1.8675
  size:
  - 0.6194
  - 0.428
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.1306
  - 2.8293
  size:
  - 1.3768
  - 0.6121
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 22.7725
  - 0.6372
  size:
  - 1.4351
  - 0.5567
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 4.4505
  - 8.7652
  size:
  - 0.7421
  - 0.4947
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.0748
  - 11.1385
  size:
  - 0.8901
  - 1.1316
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.4539
  - 8.5435
  size:
  - 0.6712
  - 0.5902
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 11.1585
  - 9.804
  size:
  - 1.1256
  - 0.5972
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 9.319
  - 12.2785
  size:
  - 1.7874
  - 0.7231
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.4386
  - 12.1014
  size:
  - 1.1955
  - 1.0773
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 12.8615
  - 8.5317
  size:
  - 1.5957
  - 0.457
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 15.4563
  - 9.2086
  size:
  - 1.3612
  - 0.7342
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 17.4114
  - 9.5612
  size:
  - 1.1521
  - 0.9856
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 17.3581
  - 12.1844
  size:
  - 0.9112
  - 0.8627
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 21.1425
  - 10.2467
  size:
  - 1.7721
  - 0.4477
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 19.1865
  - 3.9553
  size:
  - 1.2215
  - 0.6752
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 23.2531
  - 5.0427
  size:
  - 1.3142
  - 0.4738
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 14.7915
  - 5.129
  size:
  - 1.1811
  - 0.5288
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 4.7709
  - 1.006
  rcs_dbsm: -5.282995788538658
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.7866
  - 2.8293
  rcs_dbsm: -5.5356284758055505
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.319
  - 11.5669
  rcs_dbsm: -6.696911104359551
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 16.1734
  - 9.2086
  rcs_dbsm: -5.43516104718373
  movable: true
  jitter_m: 0.3
