name: plan_017
description: 'generated (hall, seed 2512055177, try 0): 27.8 x 14.9 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 27.81
    - 0.0
  - - 27.81
    - 14.87
  - - 0.0
    - 14.87
  - - 0.0
    - 0.0
- material: metal
  points:
  - - 23.3444
    - 10.2067
  - - 25.3824
    - 10.2067
- material: concrete
  points:
  - - 14.1159
    - 11.1541
  - - 14.1159
    - 13.3302
- material: plasterboard
  points:
  - - 17.7254
    - 9.7662
  - - 21.3761
    - 9.7662
boxes:
- material: concrete
  center:
  - 6.0178
  - 6.0178
  size:
  - 0.4172
  - 0.4172
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 12.0356
  - 6.0178
  size:
  - 0.4172
  - 0.4172
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 18.0533
  - 6.0178
  size:
  - 0.4172
  - 0.4172
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 24.0711
  - 6.0178
  size:
  - 0.4172
  - 0.4172
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 14.4571
  - 0.4435
  size:
  - 1.5977
  - 0.787
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 27.1569
  - 1.5401
  size:
  - 1.2062
  - 0.6691
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 27.1514
  - 4.3009
  size:
  - 1.2172
  - 0.5972
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 12.6628
  - 7.8552
  size:
  - 0.8861
  - 0.4793
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.7934
  - 4.0752
  size:
  - 1.5314
  - 0.6708
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.1092
  - 13.3098
  size:
  - 0.9633
  - 1.0117
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 21.8877
  - 1.8714
  size:
  - 0.8272
  - 0.8086
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 25.8809
  - 14.4796
  size:
  - 1.7151
  - 0.6808
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 27.465
  - 8.8994
  size:
  - 0.6702
  - 0.5899
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 19.2461
  - 1.7788
  size:
  - 1.9282
  - 0.4859
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 0.328
  - 4.6034
  size:
  - 0.5559
  - 0.432
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.5416
  - 12.5751
  size:
  - 1.7007
  - 0.5716
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 11.9999
  - 10.6248
  size:
  - 1.217
  - 0.8699
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.7111
  - 2.2863
  size:
  - 1.2305
  - 0.7936
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 27.2522
  - 6.1137
  size:
  - 1.0157
  - 1.0327
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.5995
  - 0.4866
  size:
  - 1.6602
  - 0.8733
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.9287
  - 14.245
  size:
  - 1.15
  - 0.5052
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 4.5854
  - 12.1957
  size:
  - 0.9719
  - 0.9827
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 4.2901
  - 1.2846
  size:
  - 1.6671
  - 0.5581
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 5.7255
  - 9.8414
  size:
  - 1.27
  - 0.8675
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 22.8703
  - 14.4275
  size:
  - 1.3439
  - 0.785
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.8097
  - 9.3867
  size:
  - 1.5194
  - 0.6936
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.3135
  - 12.298
  size:
  - 1.7889
  - 0.527
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 10.0533
  - 5.6357
  size:
  - 0.8488
  - 0.9389
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 1.1425
  - 14.5477
  size:
  - 0.5445
  - 0.4973
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 11.9058
  - 4.0508
  size:
  - 1.2138
  - 0.5604
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 16.6173
  - 4.2992
  size:
  - 1.6438
  - 0.6138
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 27.5392
  - 11.6483
  size:
  - 1.8438
  - 0.4417
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 12.4571
  - 2.1278
  size:
  - 1.8197
  - 0.426
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 19.054
  - 0.2557
  size:
  - 0.6108
  - 0.4113
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 22.8316
  - 8.5236
  size:
  - 1.4274
  - 0.8223
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 14.5404
  - 6.349
  size:
  - 1.3283
  - 0.7484
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.3525
  - 6.0339
  size:
  - 0.6051
  - 0.4915
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.2172
  - 2.7606
  size:
  - 1.5777
  - 0.4409
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 0.4838
  - 2.3662
  size:
  - 0.8675
  - 0.4276
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 24.6314
  - 0.9559
  size:
  - 1.8118
  - 0.5233
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 16.4447
  - 8.1817
  size:
  - 1.4525
  - 0.505
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 15.7414
  - 11.8736
  size:
  - 1.3025
  - 0.8713
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.7137
  - 5.5399
  size:
  - 1.2008
  - 0.493
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 6.4307
  - 0.8666
  size:
  - 1.6331
  - 0.4668
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 7.9755
  - 5.8397
  size:
  - 0.9274
  - 1.1952
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 24.354
  - 12.0787
  size:
  - 1.3239
  - 0.727
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.5961
  - 14.0403
  size:
  - 1.5594
  - 0.6812
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.7081
  - 14.4173
  size:
  - 1.6447
  - 0.8053
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.0893
  - 9.3946
  size:
  - 1.743
  - 0.8901
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 27.1569
  - 2.2247
  rcs_dbsm: -5.617399648458681
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.4788
  - 4.0752
  rcs_dbsm: -6.012767828731093
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 11.9999
  - 11.4098
  rcs_dbsm: -4.456791908357662
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 7.9644
  - 2.2863
  rcs_dbsm: -4.252713215121761
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.5995
  - 1.2733
  rcs_dbsm: -4.74178404254789
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.9417
  - 9.8414
  rcs_dbsm: -5.304661090592651
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.8097
  - 8.6899
  rcs_dbsm: -4.428919249590567
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 16.6173
  - 4.9561
  rcs_dbsm: -5.323389922978619
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 22.8316
  - 7.7625
  rcs_dbsm: -6.492758173572255
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 14.5404
  - 5.6248
  rcs_dbsm: -5.153763412085133
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 16.5271
  - 11.8736
  rcs_dbsm: -4.865549418429786
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.354
  - 12.7922
  rcs_dbsm: -6.386570372749413
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.2867
  - 14.0403
  rcs_dbsm: -4.154096508547099
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.0893
  - 8.5995
  rcs_dbsm: -4.460464538063474
  movable: true
  jitter_m: 0.3
