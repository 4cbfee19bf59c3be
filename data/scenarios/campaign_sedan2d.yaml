# Written by `overtake campaign design design_sedan2d.yaml`: 60 runs, a maximin Latin hypercube (best of 500 from seed 20261220) over
#   wind.speed: [4, 16]
#   wind.blows_toward_deg: one of 90 -90
#   cars[0].speed: [20, 35]
#   closing_speed: [5, 15] (cars[1].speed = cars[0].speed + closing_speed)
#   cars[1].gap: [0.75, 1.75]
#   wind.profile.amplitude: [0, 6]
#   gust_at_x_over_L: [-4, 0.5] (wind.profile.start: when car 2 is there)
# time.duration: until car 2 reaches X/L = 2 at its closing speed
# Smallest distance between two runs in the unit cube 0.4094 (random draws of 60: 0.2983 on average); centred L2 discrepancy 0.1315 (random: 0.2306).
# Edit the design file and write this again rather than editing the runs by hand.
kind: campaign
name: sedan2d
base: paper_overtaking.yaml
parallel: 1
set:
  cfd.grid: medium
  cfd.plan_view_relaxation_rate: 5
  output.snapshot_every_steps: 10
  time.end_at_contact: true
  wind.profile: {type: one_minus_cosine, start: 1.0, rise_time: 0.5, amplitude: 0.0}
runs:
  - name: sedan2d_d001
    set:
      wind.speed: 15.6368
      wind.blows_toward_deg: -90
      cars[0].speed: 24.1213
      cars[1].gap: 1.4398
      wind.profile.amplitude: 4.2289
      cars[1].speed: 32.3089
      wind.profile.start: 1.729
      time.duration: 4.89
  - name: sedan2d_d002
    set:
      wind.speed: 11.1242
      wind.blows_toward_deg: 90
      cars[0].speed: 22.0397
      cars[1].gap: 0.9165
      wind.profile.amplitude: 0.0128
      cars[1].speed: 30.5162
      wind.profile.start: 2.589
      time.duration: 4.72
  - name: sedan2d_d003
    set:
      wind.speed: 7.1627
      wind.blows_toward_deg: -90
      cars[0].speed: 27.6587
      cars[1].gap: 1.5402
      wind.profile.amplitude: 1.4609
      cars[1].speed: 33.2215
      wind.profile.start: 4.496
      time.duration: 7.2
  - name: sedan2d_d004
    set:
      wind.speed: 12.4955
      wind.blows_toward_deg: -90
      cars[0].speed: 28.6218
      cars[1].gap: 0.9451
      wind.profile.amplitude: 0.9096
      cars[1].speed: 36.2291
      wind.profile.start: 1.706
      time.duration: 5.26
  - name: sedan2d_d005
    set:
      wind.speed: 8.6545
      wind.blows_toward_deg: 90
      cars[0].speed: 24.69
      cars[1].gap: 0.7757
      wind.profile.amplitude: 3.8227
      cars[1].speed: 34.8207
      wind.profile.start: 1.53
      time.duration: 3.95
  - name: sedan2d_d006
    set:
      wind.speed: 6.9909
      wind.blows_toward_deg: 90
      cars[0].speed: 29.8137
      cars[1].gap: 1.7279
      wind.profile.amplitude: 5.2631
      cars[1].speed: 38.3681
      wind.profile.start: 3.277
      time.duration: 4.68
  - name: sedan2d_d007
    set:
      wind.speed: 9.4451
      wind.blows_toward_deg: 90
      cars[0].speed: 31.969
      cars[1].gap: 0.9287
      wind.profile.amplitude: 5.6519
      cars[1].speed: 41.6882
      wind.profile.start: 2.78
      time.duration: 4.12
  - name: sedan2d_d008
    set:
      wind.speed: 15.3341
      wind.blows_toward_deg: 90
      cars[0].speed: 26.4576
      cars[1].gap: 1.4619
      wind.profile.amplitude: 0.756
      cars[1].speed: 33.1519
      wind.profile.start: 1.501
      time.duration: 5.98
  - name: sedan2d_d009
    set:
      wind.speed: 7.8529
      wind.blows_toward_deg: 90
      cars[0].speed: 25.9912
      cars[1].gap: 1.0247
      wind.profile.amplitude: 3.088
      cars[1].speed: 31.0317
      wind.profile.start: 4.407
      time.duration: 7.94
  - name: sedan2d_d010
    set:
      wind.speed: 7.3907
      wind.blows_toward_deg: 90
      cars[0].speed: 34.9532
      cars[1].gap: 0.8165
      wind.profile.amplitude: 3.4908
      cars[1].speed: 46.1314
      wind.profile.start: 1.734
      time.duration: 3.58
  - name: sedan2d_d011
    set:
      wind.speed: 12.6335
      wind.blows_toward_deg: -90
      cars[0].speed: 26.9391
      cars[1].gap: 1.2183
      wind.profile.amplitude: 3.2458
      cars[1].speed: 39.1732
      wind.profile.start: 1.135
      time.duration: 3.27
  - name: sedan2d_d012
    set:
      wind.speed: 14.3714
      wind.blows_toward_deg: 90
      cars[0].speed: 25.2065
      cars[1].gap: 1.5297
      wind.profile.amplitude: 2.9203
      cars[1].speed: 35.1845
      wind.profile.start: 2.472
      time.duration: 4.01
  - name: sedan2d_d013
    set:
      wind.speed: 11.234
      wind.blows_toward_deg: -90
      cars[0].speed: 34.7484
      cars[1].gap: 1.1831
      wind.profile.amplitude: 1.3997
      cars[1].speed: 46.8372
      wind.profile.start: 0.968
      time.duration: 3.31
  - name: sedan2d_d014
    set:
      wind.speed: 11.445
      wind.blows_toward_deg: -90
      cars[0].speed: 21.6494
      cars[1].gap: 0.8252
      wind.profile.amplitude: 5.7622
      cars[1].speed: 29.6638
      wind.profile.start: 3.207
      time.duration: 5
  - name: sedan2d_d015
    set:
      wind.speed: 8.4694
      wind.blows_toward_deg: 90
      cars[0].speed: 30.6023
      cars[1].gap: 0.7514
      wind.profile.amplitude: 3.5724
      cars[1].speed: 42.4062
      wind.profile.start: 0.949
      time.duration: 3.39
  - name: sedan2d_d016
    set:
      wind.speed: 12.3352
      wind.blows_toward_deg: -90
      cars[0].speed: 22.9293
      cars[1].gap: 1.4207
      wind.profile.amplitude: 0.6233
      cars[1].speed: 37.4541
      wind.profile.start: 1.266
      time.duration: 2.76
  - name: sedan2d_d017
    set:
      wind.speed: 12.1839
      wind.blows_toward_deg: -90
      cars[0].speed: 29.2673
      cars[1].gap: 1.4893
      wind.profile.amplitude: 5.5486
      cars[1].speed: 41.6372
      wind.profile.start: 1.865
      time.duration: 3.24
  - name: sedan2d_d018
    set:
      wind.speed: 5.129
      wind.blows_toward_deg: -90
      cars[0].speed: 32.9066
      cars[1].gap: 1.3963
      wind.profile.amplitude: 5.0714
      cars[1].speed: 39.3633
      wind.profile.start: 3.99
      time.duration: 6.2
  - name: sedan2d_d019
    set:
      wind.speed: 10.2864
      wind.blows_toward_deg: -90
      cars[0].speed: 25.2612
      cars[1].gap: 1.2807
      wind.profile.amplitude: 1.0247
      cars[1].speed: 38.5476
      wind.profile.start: 2.137
      time.duration: 3.02
  - name: sedan2d_d020
    set:
      wind.speed: 13.3067
      wind.blows_toward_deg: -90
      cars[0].speed: 27.3804
      cars[1].gap: 1.1436
      wind.profile.amplitude: 2.5984
      cars[1].speed: 32.8433
      wind.profile.start: 5.567
      time.duration: 7.33
  - name: sedan2d_d021
    set:
      wind.speed: 10.6972
      wind.blows_toward_deg: 90
      cars[0].speed: 21.3057
      cars[1].gap: 1.2337
      wind.profile.amplitude: 3.9322
      cars[1].speed: 31.9616
      wind.profile.start: 2.61
      time.duration: 3.76
  - name: sedan2d_d022
    set:
      wind.speed: 14.9283
      wind.blows_toward_deg: -90
      cars[0].speed: 33.0922
      cars[1].gap: 1.2952
      wind.profile.amplitude: 4.8411
      cars[1].speed: 47.9084
      wind.profile.start: 0.836
      time.duration: 2.7
  - name: sedan2d_d023
    set:
      wind.speed: 9.838
      wind.blows_toward_deg: 90
      cars[0].speed: 28.4586
      cars[1].gap: 1.2112
      wind.profile.amplitude: 2.7464
      cars[1].speed: 37.2909
      wind.profile.start: 3.354
      time.duration: 4.53
  - name: sedan2d_d024
    set:
      wind.speed: 11.7904
      wind.blows_toward_deg: -90
      cars[0].speed: 20.7882
      cars[1].gap: 1.6323
      wind.profile.amplitude: 3.795
      cars[1].speed: 29.7719
      wind.profile.start: 2.286
      time.duration: 4.46
  - name: sedan2d_d025
    set:
      wind.speed: 6.3093
      wind.blows_toward_deg: 90
      cars[0].speed: 23.8151
      cars[1].gap: 1.6974
      wind.profile.amplitude: 4.6859
      cars[1].speed: 28.995
      wind.profile.start: 5.83
      time.duration: 7.73
  - name: sedan2d_d026
    set:
      wind.speed: 5.5001
      wind.blows_toward_deg: 90
      cars[0].speed: 26.5788
      cars[1].gap: 1.0954
      wind.profile.amplitude: 2.4644
      cars[1].speed: 39.9565
      wind.profile.start: 1.193
      time.duration: 3
  - name: sedan2d_d027
    set:
      wind.speed: 11.8976
      wind.blows_toward_deg: 90
      cars[0].speed: 22.6619
      cars[1].gap: 1.74
      wind.profile.amplitude: 2.3569
      cars[1].speed: 35.7221
      wind.profile.start: 1.349
      time.duration: 3.07
  - name: sedan2d_d028
    set:
      wind.speed: 5.8808
      wind.blows_toward_deg: -90
      cars[0].speed: 32.1386
      cars[1].gap: 1.6356
      wind.profile.amplitude: 3.1614
      cars[1].speed: 45.986
      wind.profile.start: 1.314
      time.duration: 2.89
  - name: sedan2d_d029
    set:
      wind.speed: 4.2469
      wind.blows_toward_deg: 90
      cars[0].speed: 20.1248
      cars[1].gap: 1.5612
      wind.profile.amplitude: 5.8501
      cars[1].speed: 27.4269
      wind.profile.start: 2.359
      time.duration: 5.48
  - name: sedan2d_d030
    set:
      wind.speed: 13.676
      wind.blows_toward_deg: -90
      cars[0].speed: 33.6782
      cars[1].gap: 1.5872
      wind.profile.amplitude: 5.1328
      cars[1].speed: 39.4201
      wind.profile.start: 3.903
      time.duration: 6.97
  - name: sedan2d_d031
    set:
      wind.speed: 5.3099
      wind.blows_toward_deg: 90
      cars[0].speed: 25.5925
      cars[1].gap: 1.6101
      wind.profile.amplitude: 0.4925
      cars[1].speed: 37.1818
      wind.profile.start: 2.722
      time.duration: 3.46
  - name: sedan2d_d032
    set:
      wind.speed: 9.2074
      wind.blows_toward_deg: 90
      cars[0].speed: 31.3157
      cars[1].gap: 0.9589
      wind.profile.amplitude: 1.5463
      cars[1].speed: 42.3715
      wind.profile.start: 2.921
      time.duration: 3.62
  - name: sedan2d_d033
    set:
      wind.speed: 15.4837
      wind.blows_toward_deg: 90
      cars[0].speed: 21.1859
      cars[1].gap: 1.7064
      wind.profile.amplitude: 1.6563
      cars[1].speed: 32.6758
      wind.profile.start: 2.672
      time.duration: 3.49
  - name: sedan2d_d034
    set:
      wind.speed: 13.5105
      wind.blows_toward_deg: -90
      cars[0].speed: 32.5171
      cars[1].gap: 1.4798
      wind.profile.amplitude: 3.3912
      cars[1].speed: 40.2267
      wind.profile.start: 1.975
      time.duration: 5.19
  - name: sedan2d_d035
    set:
      wind.speed: 10.4846
      wind.blows_toward_deg: 90
      cars[0].speed: 31.1161
      cars[1].gap: 1.3679
      wind.profile.amplitude: 4.4772
      cars[1].speed: 44.6233
      wind.profile.start: 1.388
      time.duration: 2.97
  - name: sedan2d_d036
    set:
      wind.speed: 9.1078
      wind.blows_toward_deg: 90
      cars[0].speed: 24.3264
      cars[1].gap: 1.3219
      wind.profile.amplitude: 0.3115
      cars[1].speed: 34.6281
      wind.profile.start: 1.434
      time.duration: 3.89
  - name: sedan2d_d037
    set:
      wind.speed: 8.2054
      wind.blows_toward_deg: -90
      cars[0].speed: 30.4531
      cars[1].gap: 1.5134
      wind.profile.amplitude: 0.8277
      cars[1].speed: 44.5408
      wind.profile.start: 1.168
      time.duration: 2.84
  - name: sedan2d_d038
    set:
      wind.speed: 6.5633
      wind.blows_toward_deg: 90
      cars[0].speed: 26.0906
      cars[1].gap: 0.7967
      wind.profile.amplitude: 3.6876
      cars[1].speed: 32.9866
      wind.profile.start: 2.34
      time.duration: 5.81
  - name: sedan2d_d039
    set:
      wind.speed: 6.1578
      wind.blows_toward_deg: -90
      cars[0].speed: 33.9011
      cars[1].gap: 1.34
      wind.profile.amplitude: 2.0457
      cars[1].speed: 40.1881
      wind.profile.start: 4.931
      time.duration: 6.37
  - name: sedan2d_d040
    set:
      wind.speed: 7.4144
      wind.blows_toward_deg: 90
      cars[0].speed: 34.4625
      cars[1].gap: 0.9921
      wind.profile.amplitude: 4.9182
      cars[1].speed: 48.232
      wind.profile.start: 0.784
      time.duration: 2.91
  - name: sedan2d_d041
    set:
      wind.speed: 4.5744
      wind.blows_toward_deg: -90
      cars[0].speed: 22.3173
      cars[1].gap: 1.3617
      wind.profile.amplitude: 1.9906
      cars[1].speed: 35.0155
      wind.profile.start: 1.935
      time.duration: 3.16
  - name: sedan2d_d042
    set:
      wind.speed: 4.7985
      wind.blows_toward_deg: -90
      cars[0].speed: 23.6317
      cars[1].gap: 1.0339
      wind.profile.amplitude: 1.1766
      cars[1].speed: 34.5317
      wind.profile.start: 1.926
      time.duration: 3.67
  - name: sedan2d_d043
    set:
      wind.speed: 4.8123
      wind.blows_toward_deg: -90
      cars[0].speed: 21.8361
      cars[1].gap: 1.4042
      wind.profile.amplitude: 4.5175
      cars[1].speed: 34.7739
      wind.profile.start: 1.315
      time.duration: 3.1
  - name: sedan2d_d044
    set:
      wind.speed: 10.8801
      wind.blows_toward_deg: -90
      cars[0].speed: 33.4366
      cars[1].gap: 1.2654
      wind.profile.amplitude: 4.3516
      cars[1].speed: 39.5649
      wind.profile.start: 3.917
      time.duration: 6.53
  - name: sedan2d_d045
    set:
      wind.speed: 13.0368
      wind.blows_toward_deg: 90
      cars[0].speed: 20.748
      cars[1].gap: 0.8932
      wind.profile.amplitude: 0.2678
      cars[1].speed: 26.7279
      wind.profile.start: 2.189
      time.duration: 6.69
  - name: sedan2d_d046
    set:
      wind.speed: 15.0354
      wind.blows_toward_deg: -90
      cars[0].speed: 30.0273
      cars[1].gap: 1.5681
      wind.profile.amplitude: 2.8368
      cars[1].speed: 39.2613
      wind.profile.start: 2.957
      time.duration: 4.34
  - name: sedan2d_d047
    set:
      wind.speed: 9.6837
      wind.blows_toward_deg: 90
      cars[0].speed: 27.1627
      cars[1].gap: 0.9778
      wind.profile.amplitude: 5.9473
      cars[1].speed: 37.8411
      wind.profile.start: 0.986
      time.duration: 3.75
  - name: sedan2d_d048
    set:
      wind.speed: 8.8425
      wind.blows_toward_deg: 90
      cars[0].speed: 23.0944
      cars[1].gap: 1.3012
      wind.profile.amplitude: 5.4897
      cars[1].speed: 34.9294
      wind.profile.start: 2.699
      time.duration: 3.38
  - name: sedan2d_d049
    set:
      wind.speed: 14.5777
      wind.blows_toward_deg: -90
      cars[0].speed: 28.005
      cars[1].gap: 0.8527
      wind.profile.amplitude: 2.6658
      cars[1].speed: 37.5926
      wind.profile.start: 1.984
      time.duration: 4.18
  - name: sedan2d_d050
    set:
      wind.speed: 10.0658
      wind.blows_toward_deg: 90
      cars[0].speed: 29.6448
      cars[1].gap: 1.0674
      wind.profile.amplitude: 0.5621
      cars[1].speed: 44.0769
      wind.profile.start: 2.042
      time.duration: 2.78
  - name: sedan2d_d051
    set:
      wind.speed: 6.7029
      wind.blows_toward_deg: -90
      cars[0].speed: 31.7479
      cars[1].gap: 1.1976
      wind.profile.amplitude: 2.1877
      cars[1].speed: 39.093
      wind.profile.start: 3.232
      time.duration: 5.45
  - name: sedan2d_d052
    set:
      wind.speed: 13.899
      wind.blows_toward_deg: 90
      cars[0].speed: 20.2987
      cars[1].gap: 1.123
      wind.profile.amplitude: 1.2159
      cars[1].speed: 35.1859
      wind.profile.start: 1.374
      time.duration: 2.69
  - name: sedan2d_d053
    set:
      wind.speed: 5.6246
      wind.blows_toward_deg: -90
      cars[0].speed: 30.9672
      cars[1].gap: 1.6603
      wind.profile.amplitude: 1.7294
      cars[1].speed: 41.4024
      wind.profile.start: 2.543
      time.duration: 3.84
  - name: sedan2d_d054
    set:
      wind.speed: 12.9539
      wind.blows_toward_deg: -90
      cars[0].speed: 34.0471
      cars[1].gap: 1.6742
      wind.profile.amplitude: 1.8126
      cars[1].speed: 48.2543
      wind.profile.start: 1.846
      time.duration: 2.82
  - name: sedan2d_d055
    set:
      wind.speed: 14.7598
      wind.blows_toward_deg: 90
      cars[0].speed: 24.8068
      cars[1].gap: 1.0026
      wind.profile.amplitude: 5.3359
      cars[1].speed: 32.6765
      wind.profile.start: 2.729
      time.duration: 5.09
  - name: sedan2d_d056
    set:
      wind.speed: 14.1072
      wind.blows_toward_deg: -90
      cars[0].speed: 32.2587
      cars[1].gap: 1.1162
      wind.profile.amplitude: 2.2835
      cars[1].speed: 39.4098
      wind.profile.start: 4.026
      time.duration: 5.6
  - name: sedan2d_d057
    set:
      wind.speed: 8.0032
      wind.blows_toward_deg: -90
      cars[0].speed: 23.2657
      cars[1].gap: 0.8772
      wind.profile.amplitude: 0.1106
      cars[1].speed: 32.342
      wind.profile.start: 1.487
      time.duration: 4.41
  - name: sedan2d_d058
    set:
      wind.speed: 4.0503
      wind.blows_toward_deg: 90
      cars[0].speed: 29.2424
      cars[1].gap: 0.8493
      wind.profile.amplitude: 4.1471
      cars[1].speed: 38.7332
      wind.profile.start: 2.089
      time.duration: 4.22
  - name: sedan2d_d059
    set:
      wind.speed: 7.697
      wind.blows_toward_deg: -90
      cars[0].speed: 27.937
      cars[1].gap: 1.0617
      wind.profile.amplitude: 4.7647
      cars[1].speed: 34.594
      wind.profile.start: 1.79
      time.duration: 6.01
  - name: sedan2d_d060
    set:
      wind.speed: 15.9409
      wind.blows_toward_deg: 90
      cars[0].speed: 28.984
      cars[1].gap: 1.1537
      wind.profile.amplitude: 4.0443
      cars[1].speed: 41.6501
      wind.profile.start: 1.829
      time.duration: 3.16
  - name: forced_sway_w10_gap1.25
    set:
      coupling: forced
      wind.speed: 10.0
      cars[1].gap: 1.25
      cars[0].forced: {sway_amplitude: 0.10, sway_frequency: 0.8, yaw_amplitude_deg: 1.0, yaw_frequency: 0.8}
      cars[1].forced: {sway_amplitude: 0.10, sway_frequency: 1.1, yaw_amplitude_deg: 1.0, yaw_frequency: 1.1, phase_deg: 90}
  - name: forced_yaw_w14_gap0.75
    set:
      coupling: forced
      wind.speed: 14.0
      cars[1].gap: 0.75
      cars[0].forced: {sway_amplitude: 0.05, sway_frequency: 1.5, yaw_amplitude_deg: 1.5, yaw_frequency: 0.6, phase_deg: 45}
      cars[1].forced: {sway_amplitude: 0.05, sway_frequency: 0.7, yaw_amplitude_deg: 1.5, yaw_frequency: 1.4}
  - name: forced_opposite_w8_gap1.25
    set:
      coupling: forced
      wind.speed: 8.0
      wind.blows_toward_deg: -90
      cars[1].gap: 1.25
      cars[0].forced: {sway_amplitude: 0.08, sway_frequency: 1.0, yaw_amplitude_deg: 1.2, yaw_frequency: 0.9}
      cars[1].forced: {sway_amplitude: 0.08, sway_frequency: 0.6, yaw_amplitude_deg: 1.2, yaw_frequency: 1.2, phase_deg: 60}
  - name: uncoupled_w6_gap0.75
    set:
      coupling: uncoupled
      wind.speed: 6.0
      cars[1].gap: 0.75
  - name: uncoupled_w14_gap1.75
    set:
      coupling: uncoupled
      wind.speed: 14.0
      cars[1].gap: 1.75
  - name: uncoupled_w10_gap1.25
    set:
      coupling: uncoupled
      wind.speed: 10.0
      cars[1].gap: 1.25
  - name: uncoupled_opposite_w6_gap1.75
    set:
      coupling: uncoupled
      wind.speed: 6.0
      wind.blows_toward_deg: -90
      cars[1].gap: 1.75
  - name: uncoupled_opposite_w14_gap1.75
    set:
      coupling: uncoupled
      wind.speed: 14.0
      wind.blows_toward_deg: -90
      cars[1].gap: 1.75
