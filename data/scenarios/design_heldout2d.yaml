# Held-out scenarios of the default model, fixed before it is trained: 10 runs drawn from the same
# ranges as its training design (data/scenarios/design_sedan2d.yaml) with another seed, so both
# crosswind directions and speed pairs not in training, verified with `overtake verify --campaign`.
#   overtake campaign design data/scenarios/design_heldout2d.yaml --out data/scenarios/campaign_heldout2d.yaml
# Keep the keys and set below the same as the training design's.
kind: design
name: heldout2d
base: paper_overtaking.yaml
runs: 10
seed: 7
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
