name: plan_021
description: 'generated (rooms, seed 2687901501, try 0): 24.9 x 18.2 m, 10 rooms or corridors, 15 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 24.91
    - 0.0
- material: concrete
  points:
  - - 24.91
    - 0.0
  - - 24.91
    - 18.17
- material: glass
  points:
  - - 24.91
    - 18.17
  - - 0.0
    - 18.17
- material: concrete
  points:
  - - 0.0
    - 18.17
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 9.7381
    - 0.0
  - - 9.7381
    - 6.3826
- material: concrete
  points:
  - - 9.7381
    - 7.7234
  - - 9.7381
    - 14.5853
- material: concrete
  points:
  - - 9.7381
    - 15.9197
  - - 9.7381
    - 18.17
- material: plasterboard
  points:
  - - 0.0
    - 5.3685
  - - 3.5482
    - 5.3685
- material: plasterboard
  points:
  - - 4.7866
    - 5.3685
  - - 5.9814
    - 5.3685
- material: plasterboard
  points:
  - - 7.0345
    - 5.3685
  - - 9.7381
    - 5.3685
- material: plasterboard
  points:
  - - 0.0
    - 9.5255
  - - 3.0832
    - 9.5255
- material: plasterboard
  points:
  - - 4.3942
    - 9.5255
  - - 7.112
    - 9.5255
- material: plasterboard
  points:
  - - 8.5032
    - 9.5255
  - - 9.7381
    - 9.5255
- material: concrete
  points:
  - - 0.0
    - 12.7747
  - - 1.2162
    - 12.7747
- material: concrete
  points:
  - - 2.489
    - 12.7747
  - - 5.238
    - 12.7747
- material: concrete
  points:
  - - 6.5548
    - 12.7747
  - - 9.7381
    - 12.7747
- material: glass
  points:
  - - 20.5651
    - 0.0
  - - 20.5651
    - 11.386
- material: glass
  points:
  - - 20.5651
    - 12.5382
  - - 20.5651
    - 16.3317
- material: glass
  points:
  - - 20.5651
    - 17.6464
  - - 20.5651
    - 18.17
- material: glass
  points:
  - - 9.7381
    - 3.2996
  - - 10.3238
    - 3.2996
- material: glass
  points:
  - - 11.5329
    - 3.2996
  - - 14.9569
    - 3.2996
- material: glass
  points:
  - - 16.2296
    - 3.2996
  - - 20.5651
    - 3.2996
- material: metal
  points:
  - - 14.1151
    - 0.0
  - - 14.1151
    - 1.5284
- material: metal
  points:
  - - 14.1151
    - 2.6948
  - - 14.1151
    - 3.2996
- material: plasterboard
  points:
  - - 20.5651
    - 11.1295
  - - 22.9917
    - 11.1295
- material: plasterboard
  points:
  - - 24.0604
    - 11.1295
  - - 24.91
    - 11.1295
- material: plasterboard
  points:
  - - 20.5651
    - 14.4214
  - - 22.2432
    - 14.4214
- material: plasterboard
  points:
  - - 23.5565
    - 14.4214
  - - 24.91
    - 14.4214
boxes:
- material: metal
  center:
  - 1.4384
  - 2.5816
  size:
  - 0.7178
  - 0.462
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.4567
  - 4.5805
  size:
  - 0.5562
  - 0.4628
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.0239
  - 1.7919
  size:
  - 1.2536
  - 0.8492
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.9134
  - 1.8769
  size:
  - 1.3115
  - 0.7749
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.9942
  - 0.2831
  size:
  - 0.8777
  - 0.4662
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.3509
  - 4.8717
  size:
  - 0.8935
  - 1.1309
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.4798
  - 7.7781
  size:
  - 1.6576
  - 0.6649
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.7098
  - 7.9849
  size:
  - 1.5187
  - 0.7214
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.4394
  - 11.0066
  size:
  - 1.7175
  - 0.7788
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.0961
  - 10.4172
  size:
  - 1.6833
  - 0.5372
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 8.8096
  - 11.3323
  size:
  - 1.7572
  - 0.7236
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 1.802
  - 17.3037
  size:
  - 1.6327
  - 0.4224
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 6.7654
  - 14.5703
  size:
  - 1.2873
  - 0.5148
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 0.4316
  - 14.9379
  size:
  - 1.4073
  - 0.7632
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 4.823
  - 16.1674
  size:
  - 1.7169
  - 0.4761
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 13.0225
  - 0.4523
  size:
  - 1.4429
  - 0.8047
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 16.9875
  - 1.3581
  size:
  - 1.4767
  - 0.4335
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 19.8927
  - 1.1282
  size:
  - 1.2447
  - 0.7502
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 12.2145
  - 8.8478
  size:
  - 0.54
  - 0.4919
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.0252
  - 17.6964
  size:
  - 0.8473
  - 1.0961
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.4215
  - 4.1681
  size:
  - 1.637
  - 0.7797
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.4667
  - 13.2819
  size:
  - 0.8884
  - 0.8973
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.8685
  - 15.6931
  size:
  - 1.7539
  - 0.7948
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.8369
  - 6.1529
  size:
  - 1.7121
  - 0.8829
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 19.62
  - 8.1714
  size:
  - 1.7902
  - 0.4869
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 15.8463
  - 17.8936
  size:
  - 1.2914
  - 0.4528
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 12.7397
  - 11.0237
  size:
  - 1.5635
  - 0.7404
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.1923
  - 13.4915
  size:
  - 0.9679
  - 1.1718
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 19.8827
  - 9.7067
  size:
  - 1.2648
  - 0.5103
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 18.0289
  - 11.2874
  size:
  - 1.4564
  - 0.5319
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 16.6733
  - 7.0291
  size:
  - 1.3813
  - 0.6603
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.4579
  - 9.3868
  size:
  - 1.7894
  - 0.618
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.0985
  - 17.2701
  size:
  - 1.4021
  - 0.6208
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 17.5298
  - 3.9673
  size:
  - 1.2354
  - 0.5475
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 24.3734
  - 7.2374
  size:
  - 1.1865
  - 0.9731
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 22.2945
  - 4.2735
  size:
  - 0.8999
  - 1.0792
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 24.2054
  - 0.4374
  size:
  - 0.7749
  - 0.4982
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.8527
  - 17.6839
  size:
  - 0.8723
  - 0.8684
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 23.3531
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 21.7962
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 20.2394
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 18.6825
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 17.1256
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 15.5688
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 14.0119
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 12.455
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 10.8981
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 9.3412
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 7.7844
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 6.2275
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.6706
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 3.1137
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 1.5569
  - 18.17
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 6.7985
  - 1.7919
  rcs_dbsm: -6.757204683569072
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 3.9134
  - 2.6144
  rcs_dbsm: -5.988503457144663
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.4798
  - 7.0956
  rcs_dbsm: -5.0962371820379975
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.7098
  - 8.6957
  rcs_dbsm: -6.958084145131469
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.8096
  - 10.6206
  rcs_dbsm: -6.466714350827084
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.1632
  - 14.9379
  rcs_dbsm: -6.510387486885673
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 19.8927
  - 0.4031
  rcs_dbsm: -6.142167799369106
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.6816
  - 4.1681
  rcs_dbsm: -5.829177903791484
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.8685
  - 14.9457
  rcs_dbsm: -6.058785465550156
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.0455
  - 6.1529
  rcs_dbsm: -5.903450939668875
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.7397
  - 10.3035
  rcs_dbsm: -5.872253718150763
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 16.6733
  - 6.3489
  rcs_dbsm: -5.395630587302709
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 14.7989
  - 9.3868
  rcs_dbsm: -4.376253987715456
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.7589
  - 17.2701
  rcs_dbsm: -6.168080255426159
  movable: true
  jitter_m: 0.3
