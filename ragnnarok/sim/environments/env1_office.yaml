name: env1_office
description: 'Office floor: desks and chairs, plasterboard partition, glass meeting room.'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 16.0
    - 0.0
  - - 16.0
    - 11.0
  - - 0.0
    - 11.0
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 10.0
    - 11.0
  - - 10.0
    - 9.8
- material: glass
  points:
  - - 10.0
    - 8.6
  - - 10.0
    - 7.0
- material: glass
  points:
  - - 10.0
    - 7.0
  - - 16.0
    - 7.0
- material: plasterboard
  points:
  - - 4.0
    - 0.0
  - - 4.0
    - 1.4
- material: plasterboard
  points:
  - - 4.0
    - 2.6
  - - 4.0
    - 4.8
- material: plasterboard
  points:
  - - 4.0
    - 6.0
  - - 4.0
    - 7.0
- material: plasterboard
  points:
  - - 0.0
    - 7.0
  - - 4.0
    - 7.0
boxes:
- material: wood
  center:
  - 6.0
  - 2.0
  size:
  - 1.6
  - 0.8
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.2
  - 2.0
  size:
  - 1.6
  - 0.8
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 6.0
  - 4.6
  size:
  - 1.6
  - 0.8
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 8.2
  - 4.6
  size:
  - 1.6
  - 0.8
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.2
  - 2.2
  size:
  - 1.6
  - 0.8
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.2
  - 4.6
  size:
  - 1.6
  - 0.8
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 15.6
  - 3.5
  size:
  - 0.5
  - 1.8
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 0.4
  - 9.0
  size:
  - 0.5
  - 1.2
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 13.0
  - 9.0
  size:
  - 2.4
  - 1.1
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 10.0
- material: concrete
  center:
  - 8.0
  - 7.5
  size:
  - 0.4
  - 0.4
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 2.0
  - 3.5
  size:
  - 1.2
  - 0.6
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.4
  jitter_deg: 15.0
points:
- material: metal
  position:
  - 6.0
  - 3.1
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.5
- material: metal
  position:
  - 8.2
  - 3.1
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.5
- material: metal
  position:
  - 6.0
  - 5.7
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.5
- material: metal
  position:
  - 8.2
  - 5.7
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.5
- material: metal
  position:
  - 12.2
  - 3.3
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.5
- material: metal
  position:
  - 12.2
  - 5.7
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.5
- material: metal
  position:
  - 11.8
  - 8.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.5
- material: metal
  position:
  - 14.2
  - 8.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.5
- material: metal
  position:
  - 7.0473
  - 10.4009
  rcs_dbsm: -10.0
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.5766
  - 10.3973
  rcs_dbsm: -10.0
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 6.2473
  - 9.3467
  rcs_dbsm: -10.0
  movable: true
  jitter_m: 0.3
