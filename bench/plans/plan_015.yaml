name: plan_015
description: 'generated (offices, seed 2228439693, try 1): 10.8 x 17.4 m, 6 rooms or corridors, 5 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 10.77
    - 0.0
  - - 10.77
    - 17.38
  - - 0.0
    - 17.38
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 0.0
    - 4.7514
  - - 3.3341
    - 4.7514
- material: concrete
  points:
  - - 4.5565
    - 4.7514
  - - 8.2218
    - 4.7514
- material: concrete
  points:
  - - 9.4284
    - 4.7514
  - - 10.77
    - 4.7514
- material: plasterboard
  points:
  - - 6.2175
    - 0.0
  - - 6.2175
    - 4.7514
- material: plasterboard
  points:
  - - 0.0
    - 7.6737
  - - 1.1922
    - 7.6737
- material: plasterboard
  points:
  - - 2.5782
    - 7.6737
  - - 5.3447
    - 7.6737
- material: plasterboard
  points:
  - - 6.4227
    - 7.6737
  - - 8.346
    - 7.6737
- material: plasterboard
  points:
  - - 9.7254
    - 7.6737
  - - 10.77
    - 7.6737
- material: plasterboard
  points:
  - - 3.7642
    - 7.6737
  - - 3.7642
    - 17.38
- material: glass
  points:
  - - 7.7117
    - 7.6737
  - - 7.7117
    - 17.38
boxes:
- material: wood
  center:
  - 1.4819
  - 0.4271
  size:
  - 1.3757
  - 0.7543
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.5807
  - 2.5133
  size:
  - 1.6861
  - 0.6467
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 1.4726
  - 2.7827
  size:
  - 1.8172
  - 0.5827
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 9.1663
  - 1.8504
  size:
  - 1.0295
  - 0.9587
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.86
  - 1.9012
  size:
  - 1.0065
  - 1.1849
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.1376
  - 10.7274
  size:
  - 0.9292
  - 1.1534
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.0711
  - 15.0275
  size:
  - 1.2862
  - 0.7449
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 6.474
  - 17.0281
  size:
  - 0.6038
  - 0.4789
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 5.8269
  - 10.0217
  size:
  - 0.778
  - 0.5957
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.3836
  - 17.0666
  size:
  - 1.8081
  - 0.5268
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 8.0718
  - 12.0197
  size:
  - 0.6201
  - 0.5856
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.5888
  - 5.7498
  size:
  - 1.119
  - 1.0775
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.3979
  - 5.9842
  size:
  - 1.5338
  - 0.6443
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 1.4819
  - 1.1543
  rcs_dbsm: -6.8001216510339155
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.2541
  - 2.5133
  rcs_dbsm: -5.991504482614903
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 3.0711
  - 15.75
  rcs_dbsm: -5.182490585151266
  movable: true
  jitter_m: 0.3
