# Written by `overtake campaign suggest default.h5`: 12 runs where the model's cross-validated error is largest (CV-Voronoi, Xu et al. 2014; docs/scenarios.md)
#   sedan2d_s001: in the cell of sedan2d_forced_yaw_w14_gap0.75 (its error 12.4 %)
#   sedan2d_s002: in the cell of sedan2d_sedan2d_d009 (its error 11.6 %)
#   sedan2d_s003: in the cell of sedan2d_uncoupled_opposite_w14_gap1.75 (its error 10.6 %)
#   sedan2d_s004: in the cell of sedan2d_uncoupled_w6_gap0.75 (its error 9.9 %)
#   sedan2d_s005: in the cell of sedan2d_uncoupled_opposite_w6_gap1.75 (its error 9.7 %)
#   sedan2d_s006: in the cell of sedan2d_sedan2d_d001 (its error 9.5 %)
#   sedan2d_s007: in the cell of sedan2d_sedan2d_d016 (its error 9.5 %)
#   sedan2d_s008: in the cell of sedan2d_sedan2d_d022 (its error 8.3 %)
#   sedan2d_s009: in the cell of sedan2d_sedan2d_d054 (its error 8.2 %)
#   sedan2d_s010: in the cell of sedan2d_sedan2d_d042 (its error 7.2 %)
#   sedan2d_s011: in the cell of sedan2d_sedan2d_d008 (its error 7.2 %)
#   sedan2d_s012: in the cell of sedan2d_sedan2d_d019 (its error 7.1 %)
kind: campaign
name: sedan2d_suggested
base: paper_overtaking.yaml
parallel: 1
set:
  cfd.grid: medium
  cfd.plan_view_relaxation_rate: 5
  output.snapshot_every_steps: 10
  time.end_at_contact: true
  wind.profile: {type: one_minus_cosine, start: 1.0, rise_time: 0.5, amplitude: 0.0}
runs:
  - name: sedan2d_s001
    set:
      wind.speed: 10.9059
      wind.blows_toward_deg: 90
      cars[0].speed: 20.6828
      cars[1].speed: 34.1006
      cars[1].gap: 0.8487
      wind.profile.amplitude: 5.5866
      wind.profile.start: 1.0459
      time.duration: 2.99
  - name: sedan2d_s002
    set:
      wind.speed: 0.7376
      wind.blows_toward_deg: -90
      cars[0].speed: 24.7579
      cars[1].speed: 32.7429
      cars[1].gap: 0.8764
      wind.profile.amplitude: 3.9225
      wind.profile.start: 3.9493
      time.duration: 5.01
  - name: sedan2d_s003
    set:
      wind.speed: 11.1892
      wind.blows_toward_deg: -90
      cars[0].speed: 20.6883
      cars[1].speed: 26.8971
      cars[1].gap: 1.7119
      wind.profile.amplitude: 2.4056
      wind.profile.start: 1.7403
      time.duration: 6.45
  - name: sedan2d_s004
    set:
      wind.speed: 4.9279
      wind.blows_toward_deg: -90
      cars[0].speed: 21.2006
      cars[1].speed: 28.6063
      cars[1].gap: 0.8477
      wind.profile.amplitude: 5.8512
      wind.profile.start: 1.8707
      time.duration: 5.41
  - name: sedan2d_s005
    set:
      wind.speed: 6.412
      wind.blows_toward_deg: -90
      cars[0].speed: 20.7442
      cars[1].speed: 33.4625
      cars[1].gap: 1.7275
      wind.profile.amplitude: 1.9767
      wind.profile.start: 1.2605
      time.duration: 3.15
  - name: sedan2d_s006
    set:
      wind.speed: 14.229
      wind.blows_toward_deg: -90
      cars[0].speed: 26.3259
      cars[1].speed: 40.8113
      cars[1].gap: 1.7135
      wind.profile.amplitude: 5.6698
      wind.profile.start: 0.7353
      time.duration: 2.77
  - name: sedan2d_s007
    set:
      wind.speed: 14.4132
      wind.blows_toward_deg: -90
      cars[0].speed: 26.8564
      cars[1].speed: 33.5612
      cars[1].gap: 1.5533
      wind.profile.amplitude: 1.5057
      wind.profile.start: 1.6129
      time.duration: 5.97
  - name: sedan2d_s008
    set:
      wind.speed: 2.787
      wind.blows_toward_deg: -90
      cars[0].speed: 34.7654
      cars[1].speed: 40.8596
      cars[1].gap: 1.3187
      wind.profile.amplitude: 5.7704
      wind.profile.start: 1.9549
      time.duration: 6.57
  - name: sedan2d_s009
    set:
      wind.speed: 11.7703
      wind.blows_toward_deg: -90
      cars[0].speed: 34.1283
      cars[1].speed: 45.0496
      cars[1].gap: 1.6662
      wind.profile.amplitude: 3.523
      wind.profile.start: 2.6571
      time.duration: 3.67
  - name: sedan2d_s010
    set:
      wind.speed: 13.8437
      wind.blows_toward_deg: -90
      cars[0].speed: 23.3451
      cars[1].speed: 31.6943
      cars[1].gap: 0.7528
      wind.profile.amplitude: 0.0576
      wind.profile.start: 3.4133
      time.duration: 4.8
  - name: sedan2d_s011
    set:
      wind.speed: 13.5552
      wind.blows_toward_deg: 90
      cars[0].speed: 34.2516
      cars[1].speed: 39.9085
      cars[1].gap: 1.6642
      wind.profile.amplitude: 0.8848
      wind.profile.start: 2.6805
      time.duration: 7.08
  - name: sedan2d_s012
    set:
      wind.speed: 14.8563
      wind.blows_toward_deg: -90
      cars[0].speed: 24.1165
      cars[1].speed: 30.3792
      cars[1].gap: 1.3854
      wind.profile.amplitude: 0.2572
      wind.profile.start: 4.8134
      time.duration: 6.39
