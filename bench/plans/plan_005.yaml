name: plan_005
description: 'generated (offices, seed 161328693, try 0): 24.1 x 19.7 m, 11 rooms or corridors, 11 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 24.12
    - 0.0
  - - 24.12
    - 19.74
  - - 0.0
    - 19.74
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 0.0
    - 13.8226
  - - 0.7165
    - 13.8226
- material: plasterboard
  points:
  - - 1.79
    - 13.8226
  - - 7.6985
    - 13.8226
- material: plasterboard
  points:
  - - 8.9394
    - 13.8226
  - - 11.7243
    - 13.8226
- material: plasterboard
  points:
  - - 12.9179
    - 13.8226
  - - 17.2202
    - 13.8226
- material: plasterboard
  points:
  - - 18.4699
    - 13.8226
  - - 20.9836
    - 13.8226
- material: plasterboard
  points:
  - - 22.1707
    - 13.8226
  - - 24.12
    - 13.8226
- material: plasterboard
  points:
  - - 4.8444
    - 0.0
  - - 4.8444
    - 13.8226
- material: concrete
  points:
  - - 10.2818
    - 0.0
  - - 10.2818
    - 13.8226
- material: concrete
  points:
  - - 15.5911
    - 0.0
  - - 15.5911
    - 13.8226
- material: concrete
  points:
  - - 19.1092
    - 0.0
  - - 19.1092
    - 13.8226
- material: plasterboard
  points:
  - - 0.0
    - 15.4903
  - - 4.2142
    - 15.4903
- material: plasterboard
  points:
  - - 5.5842
    - 15.4903
  - - 8.5577
    - 15.4903
- material: plasterboard
  points:
  - - 9.6108
    - 15.4903
  - - 12.9364
    - 15.4903
- material: plasterboard
  points:
  - - 14.0964
    - 15.4903
  - - 18.0877
    - 15.4903
- material: plasterboard
  points:
  - - 19.2741
    - 15.4903
  - - 22.4066
    - 15.4903
- material: plasterboard
  points:
  - - 23.7054
    - 15.4903
  - - 24.12
    - 15.4903
- material: plasterboard
  points:
  - - 6.0215
    - 15.4903
  - - 6.0215
    - 19.74
- material: glass
  points:
  - - 12.2142
    - 15.4903
  - - 12.2142
    - 18.1494
- material: glass
  points:
  - - 12.2142
    - 19.162
  - - 12.2142
    - 19.74
- material: plasterboard
  points:
  - - 17.4312
    - 15.4903
  - - 17.4312
    - 19.74
- material: plasterboard
  points:
  - - 20.959
    - 15.4903
  - - 20.959
    - 19.74
boxes:
- material: wood
  center:
  - 0.5928
  - 10.4951
  size:
  - 0.927
  - 1.0856
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.3491
  - 3.5049
  size:
  - 1.1536
  - 0.8904
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.4143
  - 2.4558
  size:
  - 1.7402
  - 0.7287
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 6.5614
  - 11.7791
  size:
  - 0.6485
  - 0.4754
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 6.4418
  - 8.7997
  size:
  - 1.3573
  - 0.4802
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 5.42
  - 0.7768
  size:
  - 1.4536
  - 0.8084
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.3965
  - 3.1652
  size:
  - 1.3605
  - 0.7452
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.6982
  - 9.8292
  size:
  - 1.934
  - 0.4468
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 5.7434
  - 5.9513
  size:
  - 1.6981
  - 0.7135
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.9604
  - 2.5164
  size:
  - 0.6216
  - 0.5747
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.2627
  - 0.5008
  size:
  - 0.9016
  - 1.1227
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.4089
  - 6.93
  size:
  - 1.0064
  - 0.9988
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.9546
  - 8.4219
  size:
  - 1.1102
  - 1.1398
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.8545
  - 0.3862
  size:
  - 1.5069
  - 0.6723
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 13.1507
  - 11.4607
  size:
  - 0.8158
  - 0.4997
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.0993
  - 7.5284
  size:
  - 1.6339
  - 0.8836
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.1287
  - 2.8695
  size:
  - 0.8248
  - 0.8356
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 12.0235
  - 3.6446
  size:
  - 1.7882
  - 0.4851
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 11.9846
  - 6.1931
  size:
  - 0.6987
  - 0.506
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.6545
  - 13.0087
  size:
  - 1.5084
  - 0.6453
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 16.9661
  - 9.0774
  size:
  - 1.5571
  - 0.8377
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 18.1909
  - 1.2814
  size:
  - 1.7366
  - 0.7179
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 19.3974
  - 10.3108
  size:
  - 0.5755
  - 0.4764
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 21.4622
  - 6.7661
  size:
  - 0.782
  - 0.4469
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.719
  - 13.294
  size:
  - 1.1165
  - 0.9571
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 21.6916
  - 9.0413
  size:
  - 0.6084
  - 0.5002
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 22.7129
  - 0.9752
  size:
  - 1.8504
  - 0.513
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 0.3493
  - 19.0624
  size:
  - 1.2502
  - 0.5986
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 6.3967
  - 17.4989
  size:
  - 1.3574
  - 0.6503
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.8322
  - 18.1657
  size:
  - 1.7504
  - 0.6891
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 14.1754
  - 17.7796
  size:
  - 1.9758
  - 0.5481
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 18.7049
  - 18.7947
  size:
  - 1.7906
  - 0.6307
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 20.5036
  - 18.1005
  size:
  - 1.3318
  - 0.8109
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 22.3061
  - 19.395
  size:
  - 0.644
  - 0.59
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 1.1287
  - 2.4558
  rcs_dbsm: -4.042247895257563
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.6738
  - 3.1652
  rcs_dbsm: -4.3185779222131035
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.7434
  - 6.6581
  rcs_dbsm: -4.389912330639043
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 14.3075
  - 7.5284
  rcs_dbsm: -6.471845689437627
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 11.3271
  - 13.0087
  rcs_dbsm: -5.24656640645669
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 16.1973
  - 9.0774
  rcs_dbsm: -5.109888005052213
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.1909
  - 0.5725
  rcs_dbsm: -4.165542456155686
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 7.0718
  - 17.4989
  rcs_dbsm: -4.2311591354422005
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.8322
  - 18.8602
  rcs_dbsm: -5.734441075836715
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 19.3703
  - 18.7947
  rcs_dbsm: -6.544408566848075
  movable: true
  jitter_m: 0.3
