# Written by `overtake campaign design design_heldout2d.yaml`: 10 runs, a maximin Latin hypercube (best of 500 from seed 7) over
#   wind.speed: [4, 16]
#   wind.blows_toward_deg: one of 90 -90
#   cars[0].speed: [20, 35]
#   closing_speed: [5, 15] (cars[1].speed = cars[0].speed + closing_speed)
#   cars[1].gap: [0.75, 1.75]
#   wind.profile.amplitude: [0, 6]
#   gust_at_x_over_L: [-4, 0.5] (wind.profile.start: when car 2 is there)
# time.duration: until car 2 reaches X/L = 2 at its closing speed
# Smallest distance between two runs in the unit cube 0.823 (random draws of 10: 0.526 on average); centred L2 discrepancy 0.3452 (random: 0.5401).
# Edit the design file and write this again rather than editing the runs by hand.
kind: campaign
name: heldout2d
base: paper_overtaking.yaml
parallel: 1
set:
  cfd.grid: medium
  cfd.plan_view_relaxation_rate: 5
  output.snapshot_every_steps: 10
  time.end_at_contact: true
  wind.profile: {type: one_minus_cosine, start: 1.0, rise_time: 0.5, amplitude: 0.0}
runs:
  - name: heldout2d_d001
    set:
      wind.speed: 10.6628
      wind.blows_toward_deg: -90
      cars[0].speed: 24.9061
      cars[1].gap: 1.4559
      wind.profile.amplitude: 0.8746
      cars[1].speed: 30.4297
      wind.profile.start: 5.807
      time.duration: 7.25
  - name: heldout2d_d002
    set:
      wind.speed: 8.7365
      wind.blows_toward_deg: -90
      cars[0].speed: 28.8467
      cars[1].gap: 1.1455
      wind.profile.amplitude: 4.0021
      cars[1].speed: 36.8192
      wind.profile.start: 2.064
      time.duration: 5.02
  - name: heldout2d_d003
    set:
      wind.speed: 8.9228
      wind.blows_toward_deg: 90
      cars[0].speed: 26.6969
      cars[1].gap: 1.5895
      wind.profile.amplitude: 1.9025
      cars[1].speed: 40.0128
      wind.profile.start: 1.597
      time.duration: 3.01
  - name: heldout2d_d004
    set:
      wind.speed: 5.3021
      wind.blows_toward_deg: -90
      cars[0].speed: 22.0095
      cars[1].gap: 1.6622
      wind.profile.amplitude: 2.7776
      cars[1].speed: 32.3362
      wind.profile.start: 1.797
      time.duration: 3.88
  - name: heldout2d_d005
    set:
      wind.speed: 7.3334
      wind.blows_toward_deg: 90
      cars[0].speed: 24.4246
      cars[1].gap: 0.9376
      wind.profile.amplitude: 4.7269
      cars[1].speed: 39.3016
      wind.profile.start: 1.832
      time.duration: 2.69
  - name: heldout2d_d006
    set:
      wind.speed: 11.6208
      wind.blows_toward_deg: 90
      cars[0].speed: 31.1587
      cars[1].gap: 0.8342
      wind.profile.amplitude: 0.0788
      cars[1].speed: 42.3612
      wind.profile.start: 2.106
      time.duration: 3.58
  - name: heldout2d_d007
    set:
      wind.speed: 15.0211
      wind.blows_toward_deg: -90
      cars[0].speed: 20.783
      cars[1].gap: 1.4452
      wind.profile.amplitude: 3.0195
      cars[1].speed: 29.2582
      wind.profile.start: 2.483
      time.duration: 4.72
  - name: heldout2d_d008
    set:
      wind.speed: 14.0459
      wind.blows_toward_deg: -90
      cars[0].speed: 34.3916
      cars[1].gap: 1.0171
      wind.profile.amplitude: 5.5453
      cars[1].speed: 47.318
      wind.profile.start: 0.941
      time.duration: 3.1
  - name: heldout2d_d009
    set:
      wind.speed: 13.1588
      wind.blows_toward_deg: 90
      cars[0].speed: 30.295
      cars[1].gap: 1.2828
      wind.profile.amplitude: 4.8563
      cars[1].speed: 36.7232
      wind.profile.start: 4.596
      time.duration: 6.23
  - name: heldout2d_d010
    set:
      wind.speed: 4.6796
      wind.blows_toward_deg: 90
      cars[0].speed: 32.7622
      cars[1].gap: 1.1609
      wind.profile.amplitude: 1.6649
      cars[1].speed: 41.7886
      wind.profile.start: 1.503
      time.duration: 4.44
