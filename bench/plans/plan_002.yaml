name: plan_002
description: 'generated (rooms, seed 3141116543, try 2): 14.1 x 13.5 m, 6 rooms or corridors, 7 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 14.05
    - 0.0
  - - 14.05
    - 13.52
  - - 0.0
    - 13.52
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 11.0476
    - 0.0
  - - 11.0476
    - 2.7142
- material: plasterboard
  points:
  - - 11.0476
    - 4.0865
  - - 11.0476
    - 9.795
- material: plasterboard
  points:
  - - 11.0476
    - 10.8357
  - - 11.0476
    - 13.52
- material: plasterboard
  points:
  - - 0.0
    - 7.7291
  - - 3.7184
    - 7.7291
- material: plasterboard
  points:
  - - 4.8506
    - 7.7291
  - - 6.1038
    - 7.7291
- material: plasterboard
  points:
  - - 7.4156
    - 7.7291
  - - 11.0476
    - 7.7291
- material: plasterboard
  points:
  - - 5.6473
    - 7.7291
  - - 5.6473
    - 9.5297
- material: plasterboard
  points:
  - - 5.6473
    - 10.555
  - - 5.6473
    - 13.52
- material: plasterboard
  points:
  - - 11.0476
    - 8.3965
  - - 11.7279
    - 8.3965
- material: plasterboard
  points:
  - - 12.7294
    - 8.3965
  - - 14.05
    - 8.3965
- material: plasterboard
  points:
  - - 11.0476
    - 3.0665
  - - 11.9905
    - 3.0665
- material: plasterboard
  points:
  - - 13.2761
    - 3.0665
  - - 14.05
    - 3.0665
boxes:
- material: wood
  center:
  - 0.4076
  - 5.286
  size:
  - 1.3766
  - 0.7152
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.2351
  - 0.7521
  size:
  - 1.4042
  - 0.7096
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.9175
  - 5.8489
  size:
  - 1.2725
  - 0.6918
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 1.8393
  - 3.0677
  size:
  - 1.4658
  - 0.8518
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 1.6223
  - 13.0467
  size:
  - 0.8465
  - 0.4956
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 2.9674
  - 9.6642
  size:
  - 1.1361
  - 0.4353
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 8.9607
  - 8.1976
  size:
  - 1.3833
  - 0.8369
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.2482
  - 10.0793
  size:
  - 1.8377
  - 0.5856
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 5.9245
  - 12.2799
  size:
  - 1.6772
  - 0.4543
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 13.6014
  - 5.1655
  size:
  - 1.2305
  - 0.7973
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.4638
  - 12.7555
  size:
  - 1.429
  - 0.658
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.4699
  - 10.1484
  size:
  - 1.0602
  - 0.8555
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 1.1152
  - 5.286
  rcs_dbsm: -5.795134605230858
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.9399
  - 0.7521
  rcs_dbsm: -4.1862400619075
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.9175
  - 6.5448
  rcs_dbsm: -5.373731288894318
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 2.6151
  - 3.0677
  rcs_dbsm: -4.3413875627864265
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.9607
  - 8.9661
  rcs_dbsm: -5.590555182203779
  movable: true
  jitter_m: 0.3
