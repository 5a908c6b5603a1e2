name: plan_016
description: 'generated (offices, seed 3884535365, try 3): 24.1 x 9.7 m, 10 rooms or corridors, 12 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 24.06
    - 0.0
  - - 24.06
    - 9.71
  - - 0.0
    - 9.71
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 0.0
    - 3.9607
  - - 1.138
    - 3.9607
- material: plasterboard
  points:
  - - 2.3966
    - 3.9607
  - - 8.4112
    - 3.9607
- material: plasterboard
  points:
  - - 9.6145
    - 3.9607
  - - 14.8032
    - 3.9607
- material: plasterboard
  points:
  - - 16.0874
    - 3.9607
  - - 19.7996
    - 3.9607
- material: plasterboard
  points:
  - - 20.7998
    - 3.9607
  - - 24.06
    - 3.9607
- material: metal
  points:
  - - 6.8452
    - 0.0
  - - 6.8452
    - 0.8275
- material: metal
  points:
  - - 6.8452
    - 2.0519
  - - 6.8452
    - 3.9607
- material: plasterboard
  points:
  - - 13.8166
    - 0.0
  - - 13.8166
    - 3.9607
- material: glass
  points:
  - - 18.5743
    - 0.0
  - - 18.5743
    - 3.9607
- material: concrete
  points:
  - - 0.0
    - 6.659
  - - 3.3655
    - 6.659
- material: concrete
  points:
  - - 4.6398
    - 6.659
  - - 6.7328
    - 6.659
- material: concrete
  points:
  - - 7.8863
    - 6.659
  - - 13.8102
    - 6.659
- material: concrete
  points:
  - - 15.0692
    - 6.659
  - - 16.5357
    - 6.659
- material: concrete
  points:
  - - 17.6575
    - 6.659
  - - 22.133
    - 6.659
- material: concrete
  points:
  - - 23.176
    - 6.659
  - - 24.06
    - 6.659
- material: plasterboard
  points:
  - - 5.2597
    - 6.659
  - - 5.2597
    - 7.6354
- material: plasterboard
  points:
  - - 5.2597
    - 8.9606
  - - 5.2597
    - 9.71
- material: plasterboard
  points:
  - - 11.3004
    - 6.659
  - - 11.3004
    - 7.747
- material: plasterboard
  points:
  - - 11.3004
    - 9.0832
  - - 11.3004
    - 9.71
- material: glass
  points:
  - - 15.9421
    - 6.659
  - - 15.9421
    - 9.71
- material: plasterboard
  points:
  - - 20.9832
    - 6.659
  - - 20.9832
    - 9.71
boxes:
- material: metal
  center:
  - 3.1034
  - 1.3208
  size:
  - 1.3337
  - 0.4677
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 0.8878
  - 0.7139
  size:
  - 1.3277
  - 0.8596
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.321
  - 1.8233
  size:
  - 1.4507
  - 0.8913
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 11.3195
  - 1.6748
  size:
  - 1.0875
  - 0.9181
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 17.2758
  - 2.2068
  size:
  - 1.5406
  - 0.6456
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 23.7989
  - 3.3117
  size:
  - 1.1982
  - 0.4023
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 19.0605
  - 2.0496
  size:
  - 1.3446
  - 0.8724
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.606
  - 9.152
  size:
  - 0.8604
  - 1.112
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.6036
  - 7.1017
  size:
  - 1.762
  - 0.7854
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.6929
  - 9.4536
  size:
  - 0.6125
  - 0.4129
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 14.3506
  - 9.021
  size:
  - 1.278
  - 0.5817
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 20.5996
  - 8.0397
  size:
  - 1.7846
  - 0.6673
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 23.5891
  - 9.1924
  size:
  - 0.8417
  - 0.8331
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 6.5439
  - 4.4139
  size:
  - 0.8062
  - 0.5664
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.5185
  - 5.3403
  size:
  - 1.4704
  - 0.6232
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 17.5084
  - 4.5317
  size:
  - 1.0622
  - 1.042
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 0.108
  - 0.7139
  rcs_dbsm: -5.137337145886072
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.5253
  - 1.8233
  rcs_dbsm: -5.349509612260906
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 17.9486
  - 2.2068
  rcs_dbsm: -4.777264698746844
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 1.6036
  - 7.8444
  rcs_dbsm: -4.453070004015812
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 19.9159
  - 8.0397
  rcs_dbsm: -4.591537419194892
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.5185
  - 6.0018
  rcs_dbsm: -6.883300095179178
  movable: true
  jitter_m: 0.3
