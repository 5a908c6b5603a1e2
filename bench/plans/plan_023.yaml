name: plan_023
description: 'generated (offices, seed 1889559468, try 2): 11.3 x 15.5 m, 6 rooms or corridors, 7 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 11.33
    - 0.0
  - - 11.33
    - 15.47
  - - 0.0
    - 15.47
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 0.0
    - 8.4271
  - - 2.8797
    - 8.4271
- material: concrete
  points:
  - - 4.2106
    - 8.4271
  - - 6.2511
    - 8.4271
- material: concrete
  points:
  - - 7.3658
    - 8.4271
  - - 9.0112
    - 8.4271
- material: concrete
  points:
  - - 10.324
    - 8.4271
  - - 11.33
    - 8.4271
- material: plasterboard
  points:
  - - 5.2451
    - 0.0
  - - 5.2451
    - 8.4271
- material: plasterboard
  points:
  - - 8.2496
    - 0.0
  - - 8.2496
    - 5.9782
- material: plasterboard
  points:
  - - 8.2496
    - 7.2128
  - - 8.2496
    - 8.4271
- material: plasterboard
  points:
  - - 0.0
    - 11.0908
  - - 0.5613
    - 11.0908
- material: plasterboard
  points:
  - - 1.6223
    - 11.0908
  - - 6.6836
    - 11.0908
- material: plasterboard
  points:
  - - 7.823
    - 11.0908
  - - 11.33
    - 11.0908
- material: plasterboard
  points:
  - - 6.1482
    - 11.0908
  - - 6.1482
    - 13.0092
- material: plasterboard
  points:
  - - 6.1482
    - 14.266
  - - 6.1482
    - 15.47
boxes:
- material: metal
  center:
  - 1.9348
  - 3.2471
  size:
  - 0.5797
  - 0.4312
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.8181
  - 1.1136
  size:
  - 1.7173
  - 0.7539
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 4.8901
  - 4.0122
  size:
  - 0.61
  - 0.4248
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.3844
  - 0.2973
  size:
  - 0.5336
  - 0.4946
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.7328
  - 0.7209
  size:
  - 1.3417
  - 0.5138
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 7.9128
  - 4.892
  size:
  - 0.5736
  - 0.5175
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.8804
  - 4.755
  size:
  - 0.9954
  - 0.9513
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 11.0342
  - 2.5782
  size:
  - 1.6201
  - 0.4915
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 3.6583
  - 12.3807
  size:
  - 0.5327
  - 0.5274
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 2.9158
  - 15.0667
  size:
  - 1.6906
  - 0.7065
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.2845
  - 13.4545
  size:
  - 1.8706
  - 0.4711
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 1.0021
  - 8.7486
  size:
  - 0.594
  - 0.5429
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.0705
  - 10.4938
  size:
  - 0.9105
  - 1.0941
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.8614
  - 10.6066
  size:
  - 1.7974
  - 0.8685
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 4.8614
  - 9.8223
  rcs_dbsm: -4.615220672583958
  movable: true
  jitter_m: 0.3
