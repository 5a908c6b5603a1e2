name: plan_000
description: 'generated (hall, seed 2968811710, try 2): 24.7 x 19.2 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 24.67
    - 0.0
  - - 24.67
    - 19.25
  - - 0.0
    - 19.25
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 0.4753
    - 3.4958
  - - 5.1902
    - 3.4958
- material: concrete
  points:
  - - 12.8786
    - 4.8091
  - - 16.1792
    - 4.8091
boxes:
- material: concrete
  center:
  - 6.541
  - 6.541
  size:
  - 0.4103
  - 0.4103
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 6.541
  - 13.082
  size:
  - 0.4103
  - 0.4103
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 13.082
  - 6.541
  size:
  - 0.4103
  - 0.4103
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 13.082
  - 13.082
  size:
  - 0.4103
  - 0.4103
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 19.6231
  - 6.541
  size:
  - 0.4103
  - 0.4103
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 19.6231
  - 13.082
  size:
  - 0.4103
  - 0.4103
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 18.5375
  - 11.0465
  size:
  - 1.4228
  - 0.4413
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 24.0838
  - 15.401
  size:
  - 1.1037
  - 1.0725
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 4.261
  - 8.7253
  size:
  - 1.1303
  - 0.4939
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 18.8284
  - 18.6083
  size:
  - 1.1834
  - 0.5098
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 1.0288
  - 18.4139
  size:
  - 1.5722
  - 0.7647
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.649
  - 12.4442
  size:
  - 0.8055
  - 1.1979
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 21.7614
  - 0.2885
  size:
  - 0.873
  - 0.477
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.1621
  - 18.7045
  size:
  - 1.0042
  - 0.991
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.6248
  - 14.8681
  size:
  - 0.5514
  - 0.4856
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.4777
  - 3.8796
  size:
  - 1.8297
  - 0.4301
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 20.5316
  - 15.0415
  size:
  - 1.448
  - 0.681
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.2793
  - 18.3749
  size:
  - 1.6502
  - 0.8515
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.5497
  - 6.561
  size:
  - 0.9994
  - 1.0067
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 24.4094
  - 8.3834
  size:
  - 1.8603
  - 0.4213
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 0.8373
  - 4.0295
  size:
  - 1.5746
  - 0.803
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.3015
  - 16.0045
  size:
  - 0.8069
  - 0.5029
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.1714
  - 10.4126
  size:
  - 0.8225
  - 0.8303
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.7555
  - 12.8834
  size:
  - 1.729
  - 0.7301
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.8687
  - 0.5607
  size:
  - 1.0344
  - 1.0215
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.8195
  - 0.4589
  size:
  - 1.1178
  - 0.8178
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 4.5728
  - 12.0067
  size:
  - 1.9727
  - 0.4393
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 11.1534
  - 13.6633
  size:
  - 1.7243
  - 0.8554
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.7684
  - 3.4121
  size:
  - 1.7033
  - 0.4038
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 23.7934
  - 1.8654
  size:
  - 1.6532
  - 0.6648
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.7811
  - 18.7423
  size:
  - 0.9154
  - 0.8111
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.3313
  - 7.79
  size:
  - 1.4044
  - 0.8988
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.8063
  - 18.9134
  size:
  - 1.0793
  - 0.5732
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 14.8574
  - 8.681
  size:
  - 1.6054
  - 0.6149
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.3323
  - 0.4562
  size:
  - 1.7263
  - 0.8123
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.079
  - 6.199
  size:
  - 0.9669
  - 0.8498
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 18.2408
  - 4.1438
  size:
  - 1.7186
  - 0.7746
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.3251
  - 3.9819
  size:
  - 1.0566
  - 0.8396
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 17.7679
  - 1.3378
  size:
  - 0.765
  - 0.4917
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.0874
  - 5.5591
  size:
  - 1.7711
  - 0.773
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 14.569
  - 18.8529
  size:
  - 1.2903
  - 0.6942
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.0994
  - 0.9064
  size:
  - 1.7129
  - 0.6703
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.1997
  - 10.5769
  size:
  - 1.9215
  - 0.498
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 1.7612
  - 18.4139
  rcs_dbsm: -4.015832257426517
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 20.5316
  - 14.351
  rcs_dbsm: -6.921782195404964
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.5036
  - 18.3749
  rcs_dbsm: -4.4913467207648985
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.8373
  - 4.781
  rcs_dbsm: -6.528460540865114
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 23.7555
  - 13.5985
  rcs_dbsm: -6.5375775144273165
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 11.9311
  - 13.6633
  rcs_dbsm: -6.152168071387203
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 23.7934
  - 2.5478
  rcs_dbsm: -5.849596888393944
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.3313
  - 6.9906
  rcs_dbsm: -4.2702327124488395
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 14.8574
  - 8.0236
  rcs_dbsm: -6.06259153100563
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.3323
  - 1.2123
  rcs_dbsm: -6.8145857944540715
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.9781
  - 4.1438
  rcs_dbsm: -6.25144938421781
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 3.8239
  - 5.5591
  rcs_dbsm: -5.389642544438319
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 14.569
  - 18.1558
  rcs_dbsm: -6.164622632614713
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.7846
  - 0.9064
  rcs_dbsm: -4.766831640193885
  movable: true
  jitter_m: 0.3
