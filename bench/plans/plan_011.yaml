name: plan_011
description: 'generated (offices, seed 2218153353, try 1): 25.1 x 16.4 m, 12 rooms or corridors, 13 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 25.1
    - 0.0
- material: glass
  points:
  - - 25.1
    - 0.0
  - - 25.1
    - 16.42
- material: concrete
  points:
  - - 25.1
    - 16.42
  - - 0.0
    - 16.42
- material: concrete
  points:
  - - 0.0
    - 16.42
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 0.0
    - 7.1011
  - - 2.6036
    - 7.1011
- material: glass
  points:
  - - 3.7173
    - 7.1011
  - - 9.2946
    - 7.1011
- material: glass
  points:
  - - 10.3933
    - 7.1011
  - - 12.5655
    - 7.1011
- material: glass
  points:
  - - 13.833
    - 7.1011
  - - 16.7714
    - 7.1011
- material: glass
  points:
  - - 17.8854
    - 7.1011
  - - 20.3633
    - 7.1011
- material: glass
  points:
  - - 21.5316
    - 7.1011
  - - 25.1
    - 7.1011
- material: plasterboard
  points:
  - - 4.2856
    - 0.0
  - - 4.2856
    - 5.1237
- material: plasterboard
  points:
  - - 4.2856
    - 6.1644
  - - 4.2856
    - 7.1011
- material: glass
  points:
  - - 10.7475
    - 0.0
  - - 10.7475
    - 7.1011
- material: plasterboard
  points:
  - - 15.9033
    - 0.0
  - - 15.9033
    - 7.1011
- material: plasterboard
  points:
  - - 19.2313
    - 0.0
  - - 19.2313
    - 7.1011
- material: plasterboard
  points:
  - - 0.0
    - 8.9078
  - - 1.6647
    - 8.9078
- material: plasterboard
  points:
  - - 2.7751
    - 8.9078
  - - 5.8589
    - 8.9078
- material: plasterboard
  points:
  - - 7.2194
    - 8.9078
  - - 9.3732
    - 8.9078
- material: plasterboard
  points:
  - - 10.7356
    - 8.9078
  - - 13.9093
    - 8.9078
- material: plasterboard
  points:
  - - 15.2486
    - 8.9078
  - - 17.5665
    - 8.9078
- material: plasterboard
  points:
  - - 18.8861
    - 8.9078
  - - 23.029
    - 8.9078
- material: plasterboard
  points:
  - - 24.1793
    - 8.9078
  - - 25.1
    - 8.9078
- material: plasterboard
  points:
  - - 4.6163
    - 8.9078
  - - 4.6163
    - 11.7526
- material: plasterboard
  points:
  - - 4.6163
    - 12.8899
  - - 4.6163
    - 16.42
- material: glass
  points:
  - - 8.1948
    - 8.9078
  - - 8.1948
    - 16.42
- material: glass
  points:
  - - 12.3622
    - 8.9078
  - - 12.3622
    - 16.42
- material: plasterboard
  points:
  - - 16.2741
    - 8.9078
  - - 16.2741
    - 16.42
- material: concrete
  points:
  - - 19.2742
    - 8.9078
  - - 19.2742
    - 16.42
boxes:
- material: wood
  center:
  - 2.5136
  - 0.8782
  size:
  - 1.6564
  - 0.7207
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.9993
  - 0.5033
  size:
  - 0.9067
  - 1.0773
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.0596
  - 1.6167
  size:
  - 1.4304
  - 0.7467
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 14.4359
  - 2.5747
  size:
  - 1.4054
  - 0.4292
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 11.1067
  - 4.1784
  size:
  - 1.7148
  - 0.6185
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.6378
  - 5.8897
  size:
  - 1.5643
  - 0.431
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 16.6814
  - 0.7123
  size:
  - 1.456
  - 0.7147
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 17.0971
  - 4.8066
  size:
  - 1.4433
  - 0.4602
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 23.9003
  - 6.7748
  size:
  - 1.8835
  - 0.5526
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 21.1323
  - 1.619
  size:
  - 1.7277
  - 0.4026
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 24.1427
  - 0.4038
  size:
  - 1.2827
  - 0.7076
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.9359
  - 15.6004
  size:
  - 1.5392
  - 0.7298
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.6414
  - 12.6747
  size:
  - 1.219
  - 0.6991
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.5355
  - 10.5976
  size:
  - 1.1293
  - 0.4233
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 6.7179
  - 16.1395
  size:
  - 1.3568
  - 0.461
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 6.5602
  - 12.6012
  size:
  - 0.8547
  - 0.9705
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.757
  - 12.8709
  size:
  - 1.3968
  - 0.8087
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.379
  - 10.4782
  size:
  - 1.6328
  - 0.4301
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 10.0521
  - 14.9656
  size:
  - 1.8101
  - 0.4529
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 14.2942
  - 11.514
  size:
  - 1.7536
  - 0.4872
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 14.1668
  - 14.2657
  size:
  - 1.5437
  - 0.8048
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 16.614
  - 14.8706
  size:
  - 0.58
  - 0.5686
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 18.4444
  - 10.9571
  size:
  - 1.5597
  - 0.7199
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 22.6113
  - 14.1452
  size:
  - 1.2822
  - 0.5057
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 24.8417
  - 14.2398
  size:
  - 0.6799
  - 0.4166
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.4876
  - 16.0219
  size:
  - 1.4449
  - 0.6963
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 25.1
  - 1.642
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.1
  - 3.284
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.1
  - 4.926
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.1
  - 6.568
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.1
  - 8.21
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.1
  - 9.852
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.1
  - 11.494
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.1
  - 13.136
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 25.1
  - 14.778
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 3.2239
  - 0.8782
  rcs_dbsm: -6.67088948333869
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.0596
  - 2.34
  rcs_dbsm: -6.385207430542634
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 16.6814
  - 1.4196
  rcs_dbsm: -5.712443309265254
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.1427
  - 1.1076
  rcs_dbsm: -4.024202826571191
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 0.221
  - 15.6004
  rcs_dbsm: -4.626113272834665
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.3409
  - 12.6747
  rcs_dbsm: -5.358868654408375
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.0027
  - 12.8709
  rcs_dbsm: -6.474697867077028
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 14.1668
  - 13.5133
  rcs_dbsm: -6.773451738189252
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.4444
  - 10.2471
  rcs_dbsm: -6.257418979741435
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 23.4876
  - 15.3237
  rcs_dbsm: -5.178507875133149
  movable: true
  jitter_m: 0.3
