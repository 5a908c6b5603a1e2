name: plan_020
description: 'generated (hall, seed 1013476761, try 5): 14.8 x 10.6 m, 1 rooms or corridors, 0 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 14.82
    - 0.0
  - - 14.82
    - 10.57
  - - 0.0
    - 10.57
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 5.4618
    - 4.4448
  - - 5.4618
    - 8.4762
- material: metal
  points:
  - - 7.59
    - 5.566
  - - 7.59
    - 9.6678
- material: concrete
  points:
  - - 6.8834
    - 6.4794
  - - 10.0772
    - 6.4794
boxes:
- material: concrete
  center:
  - 4.7682
  - 4.7682
  size:
  - 0.4207
  - 0.4207
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 9.5364
  - 4.7682
  size:
  - 0.4207
  - 0.4207
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 7.5386
  - 10.2096
  size:
  - 0.6208
  - 0.5845
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.7725
  - 4.8326
  size:
  - 1.4451
  - 0.6284
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 14.3343
  - 8.6625
  size:
  - 1.5037
  - 0.8715
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 10.5635
  - 2.693
  size:
  - 1.5885
  - 0.5689
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 14.3387
  - 2.5027
  size:
  - 1.2124
  - 0.8626
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.9503
  - 0.4993
  size:
  - 1.4958
  - 0.8986
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 12.0629
  - 10.2637
  size:
  - 1.1656
  - 0.5126
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 2.7886
  - 3.4688
  size:
  - 0.9674
  - 1.0134
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 7.7006
  - 0.3889
  size:
  - 1.7174
  - 0.6778
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 14.253
  - 5.5619
  size:
  - 1.0341
  - 0.5219
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 9.5816
  - 9.8362
  size:
  - 1.3677
  - 0.6283
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.1037
  - 2.7156
  size:
  - 1.1335
  - 0.5911
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 0.7725
  - 5.4968
  rcs_dbsm: -4.669206799522728
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.9503
  - 1.2986
  rcs_dbsm: -5.660780846612276
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.9174
  - 9.8362
  rcs_dbsm: -4.975810247254186
  movable: true
  jitter_m: 0.3
