name: plan_019
description: 'generated (rooms, seed 4088419074, try 0): 12.9 x 13.8 m, 9 rooms or corridors, 11 doorways'
walls:
- material: glass
  points:
  - - 0.0
    - 0.0
  - - 12.9
    - 0.0
- material: concrete
  points:
  - - 12.9
    - 0.0
  - - 12.9
    - 13.75
- material: concrete
  points:
  - - 12.9
    - 13.75
  - - 0.0
    - 13.75
- material: concrete
  points:
  - - 0.0
    - 13.75
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 0.0
    - 10.0811
  - - 2.3344
    - 10.0811
- material: plasterboard
  points:
  - - 3.6997
    - 10.0811
  - - 6.4187
    - 10.0811
- material: plasterboard
  points:
  - - 7.6306
    - 10.0811
  - - 12.9
    - 10.0811
- material: glass
  points:
  - - 8.3163
    - 0.0
  - - 8.3163
    - 1.9992
- material: glass
  points:
  - - 8.3163
    - 3.3415
  - - 8.3163
    - 4.6061
- material: glass
  points:
  - - 8.3163
    - 5.8695
  - - 8.3163
    - 10.0811
- material: glass
  points:
  - - 4.8854
    - 0.0
  - - 4.8854
    - 1.8727
- material: glass
  points:
  - - 4.8854
    - 2.9303
  - - 4.8854
    - 6.3982
- material: glass
  points:
  - - 4.8854
    - 7.6762
  - - 4.8854
    - 10.0811
- material: plasterboard
  points:
  - - 0.0
    - 5.8277
  - - 1.4693
    - 5.8277
- material: plasterboard
  points:
  - - 2.472
    - 5.8277
  - - 4.8854
    - 5.8277
- material: plasterboard
  points:
  - - 4.8854
    - 5.5249
  - - 6.31
    - 5.5249
- material: plasterboard
  points:
  - - 7.6955
    - 5.5249
  - - 8.3163
    - 5.5249
- material: plasterboard
  points:
  - - 8.3163
    - 5.6397
  - - 9.3566
    - 5.6397
- material: plasterboard
  points:
  - - 10.7133
    - 5.6397
  - - 12.9
    - 5.6397
- material: metal
  points:
  - - 9.8824
    - 10.0811
  - - 9.8824
    - 11.4078
- material: metal
  points:
  - - 9.8824
    - 12.5605
  - - 9.8824
    - 13.75
- material: concrete
  points:
  - - 6.6057
    - 10.0811
  - - 6.6057
    - 10.6953
- material: concrete
  points:
  - - 6.6057
    - 11.7616
  - - 6.6057
    - 13.75
boxes:
- material: metal
  center:
  - 4.4652
  - 0.8554
  size:
  - 0.7403
  - 0.4082
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.384
  - 3.9833
  size:
  - 0.5798
  - 0.5855
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.3747
  - 7.9173
  size:
  - 1.57
  - 0.6495
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.6649
  - 8.2462
  size:
  - 1.2745
  - 0.7659
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.3887
  - 0.461
  size:
  - 0.8219
  - 1.0607
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.8975
  - 7.7234
  size:
  - 1.4899
  - 0.7747
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.2743
  - 2.085
  size:
  - 1.3882
  - 0.6656
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.9328
  - 4.7554
  size:
  - 1.6687
  - 0.843
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.3109
  - 0.5618
  size:
  - 0.8006
  - 1.0235
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.5071
  - 8.0097
  size:
  - 1.836
  - 0.5263
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 4.0675
  - 11.7788
  size:
  - 1.6467
  - 0.7272
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 11.6448
  - 11.9043
  size:
  - 0.6019
  - 0.5323
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 1.6125
  - 0.0
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 3.225
  - 0.0
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.8375
  - 0.0
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 6.45
  - 0.0
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 8.0625
  - 0.0
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 9.675
  - 0.0
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 11.2875
  - 0.0
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 1.0495
  - 7.9173
  rcs_dbsm: -5.705643389268429
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.6649
  - 8.9792
  rcs_dbsm: -4.879968142016514
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 7.6348
  - 7.7234
  rcs_dbsm: -4.372962250698072
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.5916
  - 2.085
  rcs_dbsm: -6.12544966431973
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.7043
  - 4.7554
  rcs_dbsm: -4.0866313964586
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.0675
  - 12.4924
  rcs_dbsm: -6.812845101111068
  movable: true
  jitter_m: 0.3
