# Held-out scenarios of the default ROM (data/scenarios/campaign_default.yaml), fixed before it
# was trained: none of them is a training run. Three inside the training envelope (crosswind
# 6-14 m/s, gap 0.75-1.75 m) and one outside it (17 m/s), on the training grid (medium).
#   overtake campaign data/scenarios/verify_heldout.yaml --out DIR          (the full-order reruns)
#   overtake verify --campaign data/scenarios/verify_heldout.yaml --rom data/rom/default.h5 --fom-dir DIR
#
# Once each: the full-order model's plan view is relaxed toward the freestream
# (cfd.plan_view_relaxation_rate: 5, as the training campaign), and a 1 mm replica agrees with its
# run to below 0.05 %; without the relaxation the wake is chaotic and a verification needs several
# replicas per scenario (replicas: N, docs/verification.md "The full-order ensemble").
kind: campaign
name: heldout
base: paper_overtaking.yaml
parallel: 1
replicas: 1
set:
  cfd.grid: medium
  cfd.plan_view_relaxation_rate: 5
  output.snapshot_every_steps: 10
runs:
  - name: reference_w10_gap1.0
    set: {wind.speed: 10.0}
  - name: inside_w8_gap1.5
    set:
      wind.speed: 8.0
      cars[1].gap: 1.5
  - name: inside_w12_gap1.0
    set: {wind.speed: 12.0}
  - name: outside_w17_gap1.0
    set: {wind.speed: 17.0}
