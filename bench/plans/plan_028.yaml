name: plan_028
description: 'generated (rooms, seed 296076971, try 0): 17.5 x 15.1 m, 6 rooms or corridors, 8 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 17.48
    - 0.0
- material: concrete
  points:
  - - 17.48
    - 0.0
  - - 17.48
    - 15.08
- material: glass
  points:
  - - 17.48
    - 15.08
  - - 0.0
    - 15.08
- material: concrete
  points:
  - - 0.0
    - 15.08
  - - 0.0
    - 0.0
- material: glass
  points:
  - - 11.8067
    - 0.0
  - - 11.8067
    - 4.9461
- material: glass
  points:
  - - 11.8067
    - 6.2953
  - - 11.8067
    - 7.643
- material: glass
  points:
  - - 11.8067
    - 8.891
  - - 11.8067
    - 15.08
- material: plasterboard
  points:
  - - 0.0
    - 3.9556
  - - 3.0627
    - 3.9556
- material: plasterboard
  points:
  - - 4.2999
    - 3.9556
  - - 7.6283
    - 3.9556
- material: plasterboard
  points:
  - - 8.8784
    - 3.9556
  - - 11.8067
    - 3.9556
- material: plasterboard
  points:
  - - 5.2865
    - 3.9556
  - - 5.2865
    - 4.3438
- material: plasterboard
  points:
  - - 5.2865
    - 5.5492
  - - 5.2865
    - 7.6521
- material: plasterboard
  points:
  - - 5.2865
    - 8.7847
  - - 5.2865
    - 15.08
- material: glass
  points:
  - - 0.0
    - 7.013
  - - 0.5211
    - 7.013
- material: glass
  points:
  - - 1.5675
    - 7.013
  - - 5.2865
    - 7.013
- material: plasterboard
  points:
  - - 11.8067
    - 9.9593
  - - 15.8042
    - 9.9593
- material: plasterboard
  points:
  - - 17.037
    - 9.9593
  - - 17.48
    - 9.9593
boxes:
- material: wood
  center:
  - 1.4899
  - 1.8075
  size:
  - 1.5382
  - 0.8857
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 7.6582
  - 1.6998
  size:
  - 0.864
  - 0.4403
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 11.3541
  - 1.0766
  size:
  - 0.8052
  - 0.4419
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 3.982
  - 6.5061
  size:
  - 0.9089
  - 0.9137
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 4.8086
  - 13.4206
  size:
  - 0.8559
  - 0.8549
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.3551
  - 14.5554
  size:
  - 0.6102
  - 0.4453
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 9.5831
  - 6.3963
  size:
  - 1.653
  - 0.4378
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 9.4853
  - 9.3735
  size:
  - 1.7556
  - 0.8996
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.0957
  - 13.0812
  size:
  - 1.5155
  - 0.7261
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 8.7581
  - 14.7635
  size:
  - 0.8451
  - 0.533
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 14.9852
  - 4.861
  size:
  - 1.0463
  - 0.8503
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 14.0096
  - 8.3607
  size:
  - 1.2858
  - 0.4813
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 12.3806
  - 3.8088
  size:
  - 1.0478
  - 0.5407
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 14.6854
  - 12.1035
  size:
  - 1.6773
  - 0.8277
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 12.0669
  - 12.4506
  size:
  - 0.5313
  - 0.4203
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 16.7062
  - 14.6902
  size:
  - 1.2932
  - 0.6796
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 15.8909
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 14.3018
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 12.7127
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 11.1236
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 9.5345
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 7.9455
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 6.3564
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 4.7673
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 3.1782
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 1.5891
  - 15.08
  rcs_dbsm: -2.0
  movable: false
  jitter_m: 0.0
- material: metal
  position:
  - 0.697
  - 1.8075
  rcs_dbsm: -5.800011893971693
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 8.6855
  - 9.3735
  rcs_dbsm: -6.95218720904242
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.0957
  - 13.7943
  rcs_dbsm: -6.166841798278263
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.4492
  - 12.1035
  rcs_dbsm: -5.158672278827385
  movable: true
  jitter_m: 0.3
