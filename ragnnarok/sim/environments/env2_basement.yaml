name: env2_basement
description: 'Basement: a long concrete corridor with rooms on both sides, metal shelving.'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 22.0
    - 0.0
  - - 22.0
    - 12.0
  - - 0.0
    - 12.0
  - - 0.0
    - 0.0
- material: concrete
  points:
  - - 0.0
    - 5.0
  - - 1.9
    - 5.0
- material: concrete
  points:
  - - 3.1
    - 5.0
  - - 7.9
    - 5.0
- material: concrete
  points:
  - - 9.1
    - 5.0
  - - 13.4
    - 5.0
- material: concrete
  points:
  - - 14.6
    - 5.0
  - - 18.9
    - 5.0
- material: concrete
  points:
  - - 20.1
    - 5.0
  - - 22.0
    - 5.0
- material: concrete
  points:
  - - 0.0
    - 7.2
  - - 3.4
    - 7.2
- material: concrete
  points:
  - - 4.6
    - 7.2
  - - 10.4
    - 7.2
- material: concrete
  points:
  - - 11.6
    - 7.2
  - - 16.9
    - 7.2
- material: concrete
  points:
  - - 18.1
    - 7.2
  - - 22.0
    - 7.2
- material: concrete
  points:
  - - 6.0
    - 0.0
  - - 6.0
    - 5.0
- material: concrete
  points:
  - - 12.0
    - 0.0
  - - 12.0
    - 5.0
- material: concrete
  points:
  - - 17.0
    - 0.0
  - - 17.0
    - 5.0
- material: plasterboard
  points:
  - - 8.0
    - 7.2
  - - 8.0
    - 12.0
- material: plasterboard
  points:
  - - 15.0
    - 7.2
  - - 15.0
    - 12.0
boxes:
- material: metal
  center:
  - 2.0
  - 0.5
  size:
  - 2.5
  - 0.5
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 9.0
  - 0.4
  size:
  - 3.0
  - 0.5
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 21.5
  - 2.5
  size:
  - 0.5
  - 3.0
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 3.0
  - 2.8
  size:
  - 1.4
  - 0.7
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.4
  jitter_deg: 20.0
- material: wood
  center:
  - 14.5
  - 2.5
  size:
  - 1.8
  - 0.8
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.4
  jitter_deg: 15.0
- material: wood
  center:
  - 4.0
  - 10.0
  size:
  - 2.0
  - 0.9
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.4
  jitter_deg: 15.0
- material: wood
  center:
  - 11.5
  - 9.8
  size:
  - 1.2
  - 1.2
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.4
  jitter_deg: 25.0
- material: metal
  center:
  - 19.0
  - 11.5
  size:
  - 3.0
  - 0.5
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 11.0
  - 6.1
  size:
  - 0.3
  - 0.3
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 9.5
  - 3.0
  rcs_dbsm: -4.0
  movable: true
  jitter_m: 0.4
- material: metal
  position:
  - 20.0
  - 1.0
  rcs_dbsm: -4.0
  movable: true
  jitter_m: 0.4
- material: metal
  position:
  - 2.0
  - 9.0
  rcs_dbsm: -4.0
  movable: true
  jitter_m: 0.4
- material: metal
  position:
  - 13.0
  - 10.5
  rcs_dbsm: -4.0
  movable: true
  jitter_m: 0.4
- material: metal
  position:
  - 18.0
  - 9.0
  rcs_dbsm: -4.0
  movable: true
  jitter_m: 0.4
- material: metal
  position:
  - 6.5
  - 6.8
  rcs_dbsm: -4.0
  movable: true
  jitter_m: 0.4
- material: metal
  position:
  - 0.3
  - 6.1
  rcs_dbsm: 0.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 21.7
  - 6.1
  rcs_dbsm: 0.0
  movable: false
  jitter_m: 0.0
