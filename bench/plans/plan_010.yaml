name: plan_010
description: 'generated (rooms, seed 3587916967, try 1): 29.6 x 17.1 m, 11 rooms or corridors, 13 doorways'
walls:
- material: concrete
  points:
  - - 0.0
    - 0.0
  - - 29.63
    - 0.0
  - - 29.63
    - 17.05
  - - 0.0
    - 17.05
  - - 0.0
    - 0.0
- material: plasterboard
  points:
  - - 21.716
    - 0.0
  - - 21.716
    - 5.4026
- material: plasterboard
  points:
  - - 21.716
    - 6.6434
  - - 21.716
    - 12.1931
- material: plasterboard
  points:
  - - 21.716
    - 13.577
  - - 21.716
    - 17.05
- material: metal
  points:
  - - 13.1059
    - 0.0
  - - 13.1059
    - 5.2218
- material: metal
  points:
  - - 13.1059
    - 6.5686
  - - 13.1059
    - 8.2313
- material: metal
  points:
  - - 13.1059
    - 9.5006
  - - 13.1059
    - 17.05
- material: plasterboard
  points:
  - - 13.1059
    - 12.5606
  - - 14.5789
    - 12.5606
- material: plasterboard
  points:
  - - 15.7305
    - 12.5606
  - - 16.6135
    - 12.5606
- material: plasterboard
  points:
  - - 17.6549
    - 12.5606
  - - 21.716
    - 12.5606
- material: glass
  points:
  - - 21.716
    - 3.4361
  - - 27.1586
    - 3.4361
- material: glass
  points:
  - - 28.3542
    - 3.4361
  - - 29.63
    - 3.4361
- material: plasterboard
  points:
  - - 21.716
    - 7.218
  - - 27.719
    - 7.218
- material: plasterboard
  points:
  - - 28.8338
    - 7.218
  - - 29.63
    - 7.218
- material: plasterboard
  points:
  - - 26.4407
    - 3.4361
  - - 26.4407
    - 5.5768
- material: plasterboard
  points:
  - - 26.4407
    - 6.7376
  - - 26.4407
    - 7.218
- material: concrete
  points:
  - - 21.716
    - 10.2972
  - - 25.1885
    - 10.2972
- material: concrete
  points:
  - - 26.2241
    - 10.2972
  - - 29.63
    - 10.2972
- material: glass
  points:
  - - 25.3557
    - 7.218
  - - 25.3557
    - 8.4706
- material: glass
  points:
  - - 25.3557
    - 9.5369
  - - 25.3557
    - 10.2972
- material: plasterboard
  points:
  - - 21.716
    - 13.842
  - - 22.922
    - 13.842
- material: plasterboard
  points:
  - - 24.0715
    - 13.842
  - - 29.63
    - 13.842
- material: metal
  points:
  - - 25.7945
    - 10.2972
  - - 25.7945
    - 11.9854
- material: metal
  points:
  - - 25.7945
    - 13.0459
  - - 25.7945
    - 13.842
boxes:
- material: wood
  center:
  - 7.9781
  - 16.6297
  size:
  - 1.3897
  - 0.7406
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 0.3933
  - 14.7283
  size:
  - 1.4317
  - 0.6866
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 12.3306
  - 1.9425
  size:
  - 1.4506
  - 0.7073
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 5.2096
  - 5.7211
  size:
  - 1.2782
  - 0.837
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 9.2194
  - 6.9861
  size:
  - 1.6712
  - 0.719
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 12.4293
  - 3.664
  size:
  - 1.2532
  - 0.4234
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 5.591
  - 10.2161
  size:
  - 1.2677
  - 0.6282
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 0.3349
  - 8.0816
  size:
  - 1.7923
  - 0.5698
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 9.9815
  - 16.3057
  size:
  - 1.3885
  - 0.6533
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.1436
  - 0.3536
  size:
  - 0.6073
  - 0.4959
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 16.4381
  - 10.8775
  size:
  - 1.6413
  - 0.7312
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.0542
  - 11.7361
  size:
  - 1.5491
  - 0.402
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 15.9878
  - 0.3844
  size:
  - 1.4542
  - 0.6688
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 18.7076
  - 9.3436
  size:
  - 1.6932
  - 0.7793
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 18.2667
  - 2.0892
  size:
  - 1.4391
  - 0.7312
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 19.4347
  - 6.9398
  size:
  - 1.9281
  - 0.5025
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 15.5223
  - 2.809
  size:
  - 1.71
  - 0.6325
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 16.431
  - 7.3398
  size:
  - 1.3978
  - 0.6377
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.0793
  - 2.3673
  size:
  - 0.736
  - 0.4173
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 19.0987
  - 4.6089
  size:
  - 1.9795
  - 0.4367
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 21.286
  - 9.4083
  size:
  - 1.5867
  - 0.7599
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 15.983
  - 16.5806
  size:
  - 1.6578
  - 0.8387
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 20.3292
  - 16.7653
  size:
  - 0.8809
  - 0.4694
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 13.5541
  - 15.0636
  size:
  - 1.422
  - 0.7963
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 23.5041
  - 0.7903
  size:
  - 1.4806
  - 0.5331
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 24.2583
  - 4.7313
  size:
  - 1.4271
  - 0.5569
  yaw_deg: 0.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: metal
  center:
  - 29.3232
  - 4.9784
  size:
  - 1.5653
  - 0.5136
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 23.1945
  - 8.8769
  size:
  - 1.0113
  - 0.9233
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 28.775
  - 9.8447
  size:
  - 0.805
  - 1.0937
  yaw_deg: 90.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: metal
  center:
  - 23.4097
  - 11.1446
  size:
  - 1.5949
  - 0.5712
  yaw_deg: 90.0
  movable: false
  jitter_m: 0.0
  jitter_deg: 0.0
- material: wood
  center:
  - 27.8024
  - 13.4773
  size:
  - 1.4517
  - 0.6294
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 24.8142
  - 15.4005
  size:
  - 1.5217
  - 0.7427
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
- material: wood
  center:
  - 28.75
  - 15.3722
  size:
  - 1.6601
  - 0.6538
  yaw_deg: 0.0
  movable: true
  jitter_m: 0.3
  jitter_deg: 8.0
points:
- material: metal
  position:
  - 7.9781
  - 15.9094
  rcs_dbsm: -5.5922471721702065
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 12.3306
  - 1.2389
  rcs_dbsm: -5.62902335675685
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.2096
  - 6.4895
  rcs_dbsm: -5.061720941338798
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.2194
  - 6.2766
  rcs_dbsm: -6.427574517392903
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 5.591
  - 10.8802
  rcs_dbsm: -5.384141630007766
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 9.3049
  - 16.3057
  rcs_dbsm: -6.576118470450769
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 16.4381
  - 11.5931
  rcs_dbsm: -4.40675688062337
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.7076
  - 10.0832
  rcs_dbsm: -5.839101408389981
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 18.9823
  - 2.0892
  rcs_dbsm: -6.146808883819306
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 14.856
  - 2.809
  rcs_dbsm: -5.698781386174216
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.7622
  - 7.3398
  rcs_dbsm: -4.454605126420086
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 15.983
  - 15.8113
  rcs_dbsm: -6.736037988268423
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 27.8024
  - 12.8126
  rcs_dbsm: -6.0087020072783695
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 24.8142
  - 16.1219
  rcs_dbsm: -4.46935736649449
  movable: true
  jitter_m: 0.3
- material: metal
  position:
  - 28.75
  - 16.0491
  rcs_dbsm: -4.268736367268783
  movable: true
  jitter_m: 0.3
