name: plan_024
description: 'generated (offices, seed 397828459, try 0): 16.6 x 17.7 m, 9 rooms or corridors, 11 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 16.63
    - 0.0
  - - 16.63
    - 17.72
  - - 0.0
    - 17.72
  - - 0.0
    - 0.0
- material: metal
  points:
  - - 0.0
    - 10.4125
  - - 0.8121
    - 10.4125
- material: metal
  points:
  - - 1.9459
    - 10.4125
  - - 5.2003
    - 10.4125
- material: metal
  points:
  - - 6.5283
    - 10.4125
  - - 9.6001
    - 10.4125
- material: metal
  points:
  - - 10.9009
    - 10.4125
  - - 14.6046
    - 10.4125
- material: metal
  points:
  - - 15.8366
    - 10.4125
  - - 16.63
    - 10.4125
- material: concrete
  points:
  - - 4.5888
    - 0.0
  - - 4.5888
    - 4.8012
- material: concrete
  points:
  - - 4.5888
    - 5.8975
  - - 4.5888
    - 10.4125
- material: glass
  points:
  - - 8.5929
    - 0.0
  - - 8.5929
    - 10.4125
- material: concrete
  points:
  - - 11.9769
    - 0.0
  - - 11.9769
    - 10.4125
- material: plasterboard
  points:
  - - 0.0
    - 13.2103
  - - 1.541
    - 13.2103
- material: plasterboard
  points:
  - - 2.6741
    - 13.2103
  - - 6.9522
    - 13.2103
- material: plasterboard
  points:
  - - 8.3172
    - 13.2103
  - - 11.1279
    - 13.2103
- material: plasterboard
  points:
  - - 12.2042
    - 13.2103
  - - 14.7187
    - 13.2103
- material: plasterboard
  points:
  - - 15.9552
    - 13.2103
  - - 16.63
    - 13.2103
- material: glass
  points:
  - - 4.3221
    - 13.2103
  - - 4.3221
    - 15.6022
- material: glass
  points:
  - - 4.3221
    - 16.7664
  - - 4.3221
    - 17.72
- material: concrete
  points:
  - - 10.0873
    - 13.2103
  - - 10.0873
    - 15.4387
- material: concrete
  points:
  - - 10.0873
    - 16.4478
  - - 10.0873
    - 17.72
- material: plasterboard
  points:
  - - 13.4877
    - 13.2103
  - - 13.4877
    - 17.72
boxes:
- material: wood
  center:
  - 3.0597
  - 9.4993
  size:
  - 1.7265
  - 0.7587
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.9999
  - 0.5569
  size:
  - 1.0138
  - 0.5704
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 2.3829
  - 4.5668
  size:
  - 1.7986
  - 0.8879
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.1002
  - 7.1363
  size:
  - 0.5923
  - 0.5264
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.9039
  - 7.7845
  size:
  - 1.7078
  - 0.7913
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 6.3158
  - 7.8588
  size:
  - 1.3508
  - 0.4307
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 8.1275
  - 1.4996
  size:
  - 1.4493
  - 0.8309
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.9726
  - 3.5139
  size:
  - 1.7438
  - 0.8297
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.278
  - 5.0552
  size:
  - 1.176
  - 0.5298
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 11.4123
  - 4.5239
  size:
  - 0.982
  - 1.0293
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.4187
  - 7.5912
  size:
  - 1.4564
  - 0.6413
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.9275
  - 1.9191
  size:
  - 1.5474
  - 0.521
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 8.888
  - 7.712
  size:
  - 1.3411
  - 0.4901
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 14.8724
  - 0.3915
  size:
  - 1.5527
  - 0.683
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 14.7731
  - 3.2756
  size:
  - 1.0038
  - 1.0398
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.8817
  - 16.8816
  size:
  - 1.5768
  - 0.6745
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.5838
  - 17.2665
  size:
  - 1.6352
  - 0.807
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.4129
  - 15.471
  size:
  - 1.2578
  - 0.6845
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.4097
  - 17.3355
  size:
  - 1.4276
  - 0.6689
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.2521
  - 15.2276
  size:
  - 0.8664
  - 0.8385
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 14.9077
  - 17.3716
  size:
  - 1.4956
  - 0.5968
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 13.2027
  - 10.911
  size:
  - 1.2314
  - 0.8969
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 2.3303
  - 9.4993
  rcs_dbsm: -5.429764610490578
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.3829
  - 5.3607
  rcs_dbsm: -6.350712273784879
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.9039
  - 8.5302
  rcs_dbsm: -4.257310447537797
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 7.3621
  - 1.4996
  rcs_dbsm: -5.996128112877772
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.7374
  - 3.5139
  rcs_dbsm: -4.016241044819488
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 11.0893
  - 7.5912
  rcs_dbsm: -6.358249073037569
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.5689
  - 16.8816
  rcs_dbsm: -5.41159122022932
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.5838
  - 16.513
  rcs_dbsm: -5.5982993581334455
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.4129
  - 16.1633
  rcs_dbsm: -4.453555160735588
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.4097
  - 16.6511
  rcs_dbsm: -4.34952594608108
  movable: true
  jitter_m: 0.3
