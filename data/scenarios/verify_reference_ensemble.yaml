# The reference scenario on the training grid without the plan-view relaxation, run twelve times
# (replicas 1-6 mm apart in car 2's initial gap, `replica: k`): a full-order ensemble for the
# verification. The unrelaxed 2D wake is chaotic, so one full-order run is one draw and the
# verification scores the ROM against an ensemble's mean; with twelve members the mean's own
# scatter can be measured (scripts/analysis/ensemble_floor.py: each disjoint triple's mean against
# the mean of the other nine) and the ROM's error set beside it (docs/verification.md).
#   overtake campaign data/scenarios/verify_reference_ensemble.yaml --out DIR --parallel 2
#   overtake verify data/scenarios/paper_overtaking.yaml --grid medium --rom data/rom/default.h5 \
#       --fom DIR/reference_w10_gap1.0/reference_w10_gap1.0.h5 --fom DIR/reference_w10_gap1.0_r1/... (all twelve)
kind: campaign
name: reference_ensemble
base: paper_overtaking.yaml
parallel: 1
replicas: 12
set:
  cfd.grid: medium
  output.snapshot_every_steps: 10
runs:
  - name: reference_w10_gap1.0
    set: {wind.speed: 10.0}
