name: env3_hall
description: 'Open hall: concrete pillars, a glass facade with metal mullions, movable stands.'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 24.0
    - 0.0
- material: concrete
  points:
  - - 24.0
    - 0.0
  - - 24.0
    - 16.0
- material: concrete
  points:
  - - 0.0
    - 16.0
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 0.0
    - 16.0
  - - 2.0
    - 16.0
- material: glass
  points:
  - - 2.0
    - 16.0
  - - 4.0
    - 16.0
- material: glass
  points:
  - - 4.0
    - 16.0
  - - 6.0
    - 16.0
- material: glass
  points:
  - - 6.0
    - 16.0
  - - 8.0
    - 16.0
- material: glass
  points:
  - - 8.0
    - 16.0
  - - 10.0
    - 16.0
- material: glass
  points:
  - - 10.0
    - 16.0
  - - 12.0
    - 16.0
- material: glass
  points:
  - - 12.0
    - 16.0
  - - 14.0
    - 16.0
- material: glass
  points:
  - - 14.0
    - 16.0
  - - 16.0
    - 16.0
- material: glass
  points:
  - - 16.0
    - 16.0
  - - 18.0
    - 16.0
- material: glass
  points:
  - - 18.0
    - 16.0
  - - 20.0
    - 16.0
- material: glass
  points:
  - - 20.0
    - 16.0
  - - 22.0
    - 16.0
- material: glass
  points:
  - - 22.0
    - 16.0
  - - 24.0
    - 16.0
boxes:
- material: concrete
  center:
  - 6.0
  - 4.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 6.0
  - 11.0
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 12.0
  - 4.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 12.0
  - 11.0
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 18.0
  - 4.5
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: concrete
  center:
  - 18.0
  - 11.0
  size:
  - 0.6
  - 0.6
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 3.0
  - 8.0
  size:
  - 1.0
  - 1.0
  yaw_deg: 45.0
  movable: true
  jitter_m: 0.5
  jitter_deg: 30.0
- material: metal
  center:
  - 21.0
  - 8.0
  size:
  - 1.0
  - 1.0
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.5
  jitter_deg: 30.0
- material: wood
  center:
  - 9.0
  - 8.0
  size:
  - 2.0
  - 1.0
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.6
  jitter_deg: 30.0
- material: wood
  center:
  - 15.0
  - 8.0
  size:
  - 2.0
  - 1.0
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.6
  jitter_deg: 30.0
- material: wood
  center:
  - 12.0
  - 1.2
  size:
  - 4.0
  - 0.8
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: plasterboard
  center:
  - 22.5
  - 14.0
  size:
  - 2.0
  - 3.0
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
points:
- material: metal
  position:
  - 2.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 6.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 8.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 10.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 12.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 14.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 16.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 18.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 20.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 22.0
  - 15.95
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.5
  - 3.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.8
- material: metal
  position:
  - 19.5
  - 3.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.8
- material: metal
  position:
  - 4.5
  - 13.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.8
- material: metal
  position:
  - 19.5
  - 13.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.8
- material: metal
  position:
  - 12.0
  - 14.0
  rcs_dbsm: -6.0
  movable: true
  jitter_m: 0.8
