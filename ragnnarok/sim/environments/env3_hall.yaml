name: env3_hall
description: 'Open hall (18 x 12 m): concrete pillars, a glass facade with metal mullions, movable stands.'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 18.0
    - 0.0
- material: concrete
  points:
  - - 18.0
    - 0.0
  - - 18.0
    - 12.0
- material: concrete
  points:
  - - 0.0
    - 12.0
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 0.0
    - 12.0
  - - 1.5
    - 12.0
- material: glass
  points:
  - - 1.5
    - 12.0
  - - 3.0
    - 12.0
- material: glass
  points:
  - - 3.0
    - 12.0
  - - 4.5
    - 12.0
- material: glass
  points:
  - - 4.5
    - 12.0
  - - 6.0
    - 12.0
- material: glass
  points:
  - - 6.0
    - 12.0
  - - 7.5
    - 12.0
- material: glass
  points:
  - - 7.5
    - 12.0
  - - 9.0
    - 12.0
- material: glass
  points:
  - - 9.0
    - 12.0
  - - 10.5
    - 12.0
- material: glass
  points:
  - - 10.5
    - 12.0
  - - 12.0
    - 12.0
- material: glass
  points:
  - - 12.0
    - 12.0
  - - 13.5
    - 12.0
- material: glass
  points:
  - - 13.5
    - 12.0
  - - 15.0
    - 12.0
- material: glass
  points:
  - - 15.0
    - 12.0
  - - 16.5
    - 12.0
- material: glass
  points:
  - - 16.5
    - 12.0
  - - 18.0
    - 12.0
boxes:
- material: concrete
  center:
  - 4.5
  - 3.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 4.5
  - 8.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 9.0
  - 3.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 9.0
  - 8.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 13.5
  - 3.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 13.5
  - 8.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 2.2
  - 6.0
  size:
  - 0.9
  - 0.9
  yaw_deg: 45.0
  movable: true
  jitter_m: 0.4
  jitter_deg: 30.0
- material: metal
  center:
  - 15.8
  - 6.0
  size:
  - 0.9
  - 0.9
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.4
  jitter_deg: 30.0
- material: wood
  center:
  - 6.8
  - 6.0
  size:
  - 1.8
  - 0.9
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.5
  jitter_deg: 30.0
- material: wood
  center:
  - 11.2
  - 6.0
  size:
  - 1.8
  - 0.9
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.5
  jitter_deg: 30.0
- material: wood
  center:
  - 9.0
  - 1.0
  size:
  - 3.5
  - 0.7
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: plasterboard
  center:
  - 16.8
  - 10.5
  size:
  - 1.6
  - 2.2
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 1.5
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 3.0
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.5
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 6.0
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 7.5
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 9.0
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 10.5
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 12.0
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 13.5
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 15.0
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.5
  - 11.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 3.0
  - 2.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.6
- material: metal
  position:
  - 15.0
  - 2.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.6
- material: metal
  position:
  - 3.0
  - 10.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.6
- material: metal
  position:
  - 14.5
  - 9.5
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.6
- material: metal
  position:
  - 9.0
  - 10.5
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.6
