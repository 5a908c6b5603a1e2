name: plan_014
description: 'generated (rooms, seed 121999420, try 0): 28.3 x 17.5 m, 7 rooms or corridors, 11 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 28.29
    - 0.0
  - - 28.29
    - 17.54
  - - 0.0
    - 17.54
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 19.9776
    - 0.0
  - - 19.9776
    - 8.5307
- material: concrete
  points:
  - - 19.9776
    - 9.8797
  - - 19.9776
    - 14.7568
- material: concrete
  points:
  - - 19.9776
    - 16.0545
  - - 19.9776
    - 17.54
- material: plasterboard
  points:
  - - 4.3633
    - 0.0
  - - 4.3633
    - 6.8608
- material: plasterboard
  points:
  - - 4.3633
    - 8.0914
  - - 4.3633
    - 11.2809
- material: plasterboard
  points:
  - - 4.3633
    - 12.5043
  - - 4.3633
    - 17.54
- material: plasterboard
  points:
  - - 0.0
    - 5.6833
  - - 0.8429
    - 5.6833
- material: plasterboard
  points:
  - - 2.167
    - 5.6833
  - - 4.3633
    - 5.6833
- material: concrete
  points:
  - - 16.3931
    - 0.0
  - - 16.3931
    - 0.8164
- material: concrete
  points:
  - - 16.3931
    - 1.9687
  - - 16.3931
    - 15.7618
- material: concrete
  points:
  - - 16.3931
    - 17.0932
  - - 16.3931
    - 17.54
- material: plasterboard
  points:
  - - 4.3633
    - 5.0734
  - - 7.4827
    - 5.0734
- material: plasterboard
  points:
  - - 8.8758
    - 5.0734
  - - 13.6826
    - 5.0734
- material: plasterboard
  points:
  - - 14.7359
    - 5.0734
  - - 16.3931
    - 5.0734
- material: metal
  points:
  - - 19.9776
    - 5.1558
  - - 22.8539
    - 5.1558
- material: metal
  points:
  - - 24.2041
    - 5.1558
  - - 25.3381
    - 5.1558
- material: metal
  points:
  - - 26.387
    - 5.1558
  - - 28.29
    - 5.1558
boxes:
- material: wood
  center:
  - 1.4011
  - 0.4341
  size:
  - 1.5041
  - 0.7681
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.9244
  - 4.815
  size:
  - 1.6366
  - 0.543
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 3.9297
  - 0.543
  size:
  - 0.7673
  - 0.5657
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.2377
  - 14.6156
  size:
  - 1.7883
  - 0.7613
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.8505
  - 17.0849
  size:
  - 0.8467
  - 0.8102
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.2263
  - 16.8223
  size:
  - 1.3354
  - 0.4181
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 1.4269
  - 8.1531
  size:
  - 1.3125
  - 0.7163
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.2619
  - 2.995
  size:
  - 0.5338
  - 0.5612
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.5667
  - 3.502
  size:
  - 1.3592
  - 0.7834
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.8731
  - 0.6715
  size:
  - 1.2429
  - 0.6489
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.3154
  - 0.5745
  size:
  - 1.1711
  - 1.0489
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 14.4475
  - 0.3001
  size:
  - 1.798
  - 0.5003
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 12.0579
  - 0.9158
  size:
  - 1.7315
  - 0.4845
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 15.3678
  - 3.3802
  size:
  - 1.9505
  - 0.5528
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 6.3727
  - 16.8554
  size:
  - 1.2693
  - 0.7555
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.8589
  - 14.7552
  size:
  - 1.4195
  - 0.8911
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.3882
  - 13.6598
  size:
  - 1.9098
  - 0.4683
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 11.2502
  - 5.7046
  size:
  - 0.8213
  - 1.1626
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.6649
  - 12.6911
  size:
  - 1.5405
  - 0.5815
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 8.2205
  - 8.8147
  size:
  - 1.6722
  - 0.7863
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.5706
  - 7.1787
  size:
  - 1.545
  - 0.4787
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 12.3092
  - 9.5813
  size:
  - 1.4822
  - 0.6253
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.0434
  - 14.8232
  size:
  - 0.6673
  - 0.5373
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.7496
  - 15.3098
  size:
  - 1.7689
  - 0.748
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.8854
  - 15.8056
  size:
  - 0.7818
  - 0.4961
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 11.3682
  - 14.1067
  size:
  - 1.0295
  - 0.418
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 15.4729
  - 9.2183
  size:
  - 1.7404
  - 0.8817
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.712
  - 5.6365
  size:
  - 0.8171
  - 1.0262
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.1964
  - 3.7394
  size:
  - 1.4625
  - 0.7381
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 16.8353
  - 11.632
  size:
  - 1.4806
  - 0.7845
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 17.8364
  - 6.8085
  size:
  - 1.6817
  - 0.8312
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 19.5652
  - 6.148
  size:
  - 1.7388
  - 0.7248
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 27.8182
  - 1.3956
  size:
  - 1.2542
  - 0.8436
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.3467
  - 1.6343
  size:
  - 0.6382
  - 0.4166
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 25.712
  - 1.6199
  size:
  - 1.1965
  - 1.012
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 25.1196
  - 16.7906
  size:
  - 1.3987
  - 0.7622
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 26.9971
  - 17.2396
  size:
  - 1.0489
  - 0.5008
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 22.3145
  - 8.4385
  size:
  - 1.0823
  - 1.151
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 22.7331
  - 13.7959
  size:
  - 0.8806
  - 1.1677
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.2626
  - 16.8488
  size:
  - 1.2823
  - 0.7365
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 25.5906
  - 8.3426
  size:
  - 1.4835
  - 0.89
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 24.6269
  - 10.4356
  size:
  - 1.386
  - 0.6615
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 21.286
  - 16.9738
  size:
  - 1.0324
  - 1.0316
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 27.8256
  - 8.5806
  size:
  - 0.8288
  - 0.8034
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 28.014
  - 12.8955
  size:
  - 1.6862
  - 0.452
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 27.9717
  - 10.4995
  size:
  - 1.0699
  - 0.5365
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 1.4011
  - 1.1681
  rcs_dbsm: -6.9050563174454584
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.2377
  - 15.3462
  rcs_dbsm: -6.919924938565309
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.1351
  - 8.1531
  rcs_dbsm: -6.797332173836249
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.5667
  - 2.7603
  rcs_dbsm: -5.394183358796122
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.5475
  - 0.6715
  rcs_dbsm: -4.344237614888321
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 7.1004
  - 16.8554
  rcs_dbsm: -6.027797485272837
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.6545
  - 14.7552
  rcs_dbsm: -4.241377570904651
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.9637
  - 8.8147
  rcs_dbsm: -5.161051634976098
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 11.6465
  - 9.5813
  rcs_dbsm: -5.270545639052604
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 13.7496
  - 16.0339
  rcs_dbsm: -4.323722556511077
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.4729
  - 10.0092
  rcs_dbsm: -6.056264573921771
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 19.1964
  - 3.0204
  rcs_dbsm: -5.909821337844791
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 17.5776
  - 11.632
  rcs_dbsm: -5.834214985763966
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 17.0708
  - 6.8085
  rcs_dbsm: -4.6806953849291775
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.8528
  - 6.148
  rcs_dbsm: -6.0495697200787
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 27.0464
  - 1.3956
  rcs_dbsm: -4.288545667058497
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 25.8507
  - 16.7906
  rcs_dbsm: -5.382570461177779
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 22.5444
  - 16.8488
  rcs_dbsm: -6.326790624971003
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.7956
  - 8.3426
  rcs_dbsm: -6.9662471860427235
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.6269
  - 9.7549
  rcs_dbsm: -4.2412899045260035
  movable: true
  jitter_m: 0.3
