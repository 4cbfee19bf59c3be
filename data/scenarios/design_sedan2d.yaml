# The design of the default model's training campaign: 60 two-way runs spread over the envelope
# users ask for by a maximin Latin hypercube (docs/scenarios.md, "Designing a campaign"), plus the forced-motion and
# uncoupled runs the map needs to tell the cars' own motion and the gap apart (docs/rom.md).
#   overtake campaign design data/scenarios/design_sedan2d.yaml --out data/scenarios/campaign_sedan2d.yaml
# Every run: the reference scenario on the medium grid, 1 ms exchange, the plan view relaxed
# toward the freestream (docs/cfd.md), a one-minus-cosine gust (rise 0.5 s) whose amplitude (0:
# none) and position in the pass (car 2's X/L when it starts) are design keys, and an end at
# contact (the crosswind toward -y closes the gap; the solver has no contact model). Each run
# lasts until car 2 reaches X/L = +2.
kind: design
name: sedan2d
base: paper_overtaking.yaml
runs: 60
seed: 20261220
candidates: 500
parallel: 1
set:
  cfd.grid: medium
  cfd.plan_view_relaxation_rate: 5
  output.snapshot_every_steps: 10
  time.end_at_contact: true
  wind.profile: {type: one_minus_cosine, start: 1.0, rise_time: 0.5, amplitude: 0.0}
keys:
  wind.speed: [4.0, 16.0]
  wind.blows_toward_deg: {values: [90, -90]}
  cars[0].speed: [20.0, 35.0]
  closing_speed: [5.0, 15.0]
  cars[1].gap: [0.75, 1.75]
  wind.profile.amplitude: [0.0, 6.0]
  gust_at_x_over_L: [-4.0, 0.5]
duration: {to_x_over_L: 2.0}
extra_runs:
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
