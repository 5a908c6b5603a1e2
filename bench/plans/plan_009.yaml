name: plan_009
description: 'generated (hall, seed 2214077229, try 1): 28.5 x 17.3 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 28.52
    - 0.0
  - - 28.52
    - 17.32
  - - 0.0
    - 17.32
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 12.5423
    - 13.0373
  - - 15.6382
    - 13.0373
- material: concrete
  points:
  - - 14.8704
    - 9.4509
  - - 19.2164
    - 9.4509
boxes:
- material: concrete
  center:
  - 5.4074
  - 5.4074
  size:
  - 0.4426
  - 0.4426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 5.4074
  - 10.8148
  size:
  - 0.4426
  - 0.4426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 10.8148
  - 5.4074
  size:
  - 0.4426
  - 0.4426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 10.8148
  - 10.8148
  size:
  - 0.4426
  - 0.4426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 16.2222
  - 5.4074
  size:
  - 0.4426
  - 0.4426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 16.2222
  - 10.8148
  size:
  - 0.4426
  - 0.4426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 21.6296
  - 5.4074
  size:
  - 0.4426
  - 0.4426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 21.6296
  - 10.8148
  size:
  - 0.4426
  - 0.4426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 6.706
  - 15.4076
  size:
  - 0.6798
  - 0.5156
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.9261
  - 2.7435
  size:
  - 1.5485
  - 0.7064
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.0527
  - 0.2784
  size:
  - 0.7278
  - 0.4569
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 27.6417
  - 16.4111
  size:
  - 1.7177
  - 0.6004
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.4743
  - 13.7185
  size:
  - 1.1275
  - 1.0497
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 28.1534
  - 13.7906
  size:
  - 1.2643
  - 0.6332
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 16.8978
  - 1.617
  size:
  - 1.321
  - 0.6082
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 7.4988
  - 4.4622
  size:
  - 1.0514
  - 1.1452
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.9834
  - 11.627
  size:
  - 1.9722
  - 0.4255
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 28.0811
  - 1.4566
  size:
  - 1.6749
  - 0.7779
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.3652
  - 16.8841
  size:
  - 1.5099
  - 0.7718
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.2908
  - 5.9024
  size:
  - 1.4648
  - 0.4817
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 0.452
  - 2.5534
  size:
  - 0.8835
  - 0.804
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.4768
  - 13.0343
  size:
  - 1.7113
  - 0.8536
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.3586
  - 16.9251
  size:
  - 1.7148
  - 0.6898
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 28.0516
  - 4.6367
  size:
  - 0.8369
  - 1.0582
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 28.176
  - 7.5643
  size:
  - 0.8244
  - 0.588
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.4096
  - 0.32
  size:
  - 0.5399
  - 0.4572
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.4524
  - 16.7697
  size:
  - 0.8926
  - 1.0006
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.4954
  - 0.4813
  size:
  - 1.5768
  - 0.8627
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.02
  - 8.1521
  size:
  - 1.52
  - 0.8355
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.9427
  - 16.7535
  size:
  - 1.1243
  - 1.033
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.9058
  - 16.925
  size:
  - 1.2591
  - 0.6899
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 27.9349
  - 9.5799
  size:
  - 1.0702
  - 1.1103
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.4901
  - 15.1866
  size:
  - 1.7913
  - 0.7448
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.9727
  - 0.6457
  size:
  - 1.1915
  - 1.0073
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 7.674
  - 7.6405
  size:
  - 1.5012
  - 0.8437
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.7507
  - 15.8623
  size:
  - 1.4013
  - 0.814
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 4.658
  - 2.2136
  size:
  - 0.5162
  - 0.4723
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.63
  - 0.7854
  size:
  - 1.4708
  - 0.7098
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 25.4936
  - 5.9004
  size:
  - 1.0166
  - 0.5166
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 23.5792
  - 13.3999
  size:
  - 1.7982
  - 0.4732
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 19.7899
  - 3.1842
  size:
  - 1.2001
  - 0.581
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 18.4534
  - 13.273
  size:
  - 1.788
  - 0.6995
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 26.1026
  - 0.6702
  size:
  - 1.2403
  - 0.7259
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.2861
  - 4.9223
  size:
  - 1.6145
  - 0.7049
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.9321
  - 0.7434
  size:
  - 1.3868
  - 0.6219
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.5412
  - 3.7369
  size:
  - 1.5361
  - 0.617
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.2843
  - 7.9419
  size:
  - 0.5468
  - 0.4687
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.8452
  - 9.7607
  size:
  - 1.5904
  - 0.6307
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 22.8232
  - 7.7049
  size:
  - 1.3967
  - 0.7261
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 13.1379
  - 4.1607
  size:
  - 0.8304
  - 0.5165
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 25.7664
  - 16.7649
  size:
  - 1.0102
  - 1.0616
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.6448
  - 9.2387
  size:
  - 1.5837
  - 0.6587
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 9.9261
  - 3.4467
  rcs_dbsm: -6.2822058478098315
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 28.2919
  - 16.4111
  rcs_dbsm: -5.499070751632379
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 17.5519
  - 1.617
  rcs_dbsm: -6.08938916294627
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 3.3652
  - 16.1482
  rcs_dbsm: -4.99669969669725
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 19.3586
  - 16.2302
  rcs_dbsm: -6.344938073961585
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.4954
  - 1.2627
  rcs_dbsm: -6.173250266826553
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.02
  - 7.3844
  rcs_dbsm: -5.80279927059724
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.2125
  - 15.1866
  rcs_dbsm: -4.241441045048054
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.4458
  - 7.6405
  rcs_dbsm: -5.322402398810736
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.7507
  - 15.1053
  rcs_dbsm: -5.2735705522721545
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.9251
  - 0.7854
  rcs_dbsm: -5.9495264097739
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.4534
  - 12.5732
  rcs_dbsm: -6.679952264559849
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 25.3897
  - 0.6702
  rcs_dbsm: -4.694830619235457
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 3.9886
  - 4.9223
  rcs_dbsm: -4.701623380031417
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 7.593
  - 0.7434
  rcs_dbsm: -6.269010654043303
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.1997
  - 3.7369
  rcs_dbsm: -6.427150148658317
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.8452
  - 10.4261
  rcs_dbsm: -4.556402015278353
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 23.5362
  - 7.7049
  rcs_dbsm: -5.298436262237869
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.3241
  - 9.2387
  rcs_dbsm: -4.239991747386725
  movable: true
  jitter_m: 0.3
