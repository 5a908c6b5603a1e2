name: plan_029
description: 'generated (offices, seed 1425869459, try 0): 11.6 x 18.5 m, 4 rooms or corridors, 4 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 11.61
    - 0.0
  - - 11.61
    - 18.49
  - - 0.0
    - 18.49
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 0.0
    - 14.6855
  - - 1.6785
    - 14.6855
- material: concrete
  points:
  - - 2.7711
    - 14.6855
  - - 4.8693
    - 14.6855
- material: concrete
  points:
  - - 6.1735
    - 14.6855
  - - 7.9643
    - 14.6855
- material: concrete
  points:
  - - 9.3621
    - 14.6855
  - - 11.61
    - 14.6855
- material: glass
  points:
  - - 4.0322
    - 0.0
  - - 4.0322
    - 9.2218
- material: glass
  points:
  - - 4.0322
    - 10.3148
  - - 4.0322
    - 14.6855
- material: plasterboard
  points:
  - - 7.3874
    - 0.0
  - - 7.3874
    - 14.6855
boxes:
- material: metal
  center:
  - 1.7567
  - 0.26
  size:
  - 0.744
  - 0.4199
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.0515
  - 2.2534
  size:
  - 0.8305
  - 0.9229
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.3918
  - 8.9271
  size:
  - 1.2249
  - 0.6837
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.4007
  - 7.2347
  size:
  - 1.4605
  - 0.6494
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.9368
  - 1.2035
  size:
  - 1.571
  - 0.8012
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.0137
  - 12.5937
  size:
  - 0.6475
  - 0.4582
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.0605
  - 9.4833
  size:
  - 0.5538
  - 0.4618
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.5615
  - 0.6229
  size:
  - 0.9136
  - 1.1459
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.8713
  - 12.1593
  size:
  - 1.2167
  - 0.7451
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 10.9082
  - 2.6872
  size:
  - 1.3036
  - 0.6407
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.0171
  - 0.8753
  size:
  - 1.6506
  - 0.7407
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.1714
  - 6.6201
  size:
  - 1.9792
  - 0.4655
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 11.0042
  - 0.591
  size:
  - 1.07
  - 1.0821
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.473
  - 9.6328
  size:
  - 1.7923
  - 0.7945
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 11.2592
  - 7.8471
  size:
  - 0.6015
  - 0.5799
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 11.2809
  - 16.7358
  size:
  - 0.8088
  - 0.5582
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 3.1777
  - 17.2285
  size:
  - 1.0534
  - 0.5353
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 1.0837
  - 8.9271
  rcs_dbsm: -5.138188034925463
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 4.7259
  - 7.2347
  rcs_dbsm: -4.833515506894486
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.1862
  - 1.2035
  rcs_dbsm: -6.796448946876264
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.8713
  - 12.8819
  rcs_dbsm: -6.295474201499074
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 10.9082
  - 2.0169
  rcs_dbsm: -6.138016478928203
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.2967
  - 0.8753
  rcs_dbsm: -4.6371737865116245
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.473
  - 8.8855
  rcs_dbsm: -5.584031888535858
  movable: true
  jitter_m: 0.3
