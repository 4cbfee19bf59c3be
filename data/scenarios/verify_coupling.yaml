# The reference scenario run uncoupled on the held-out campaign's grid and model (as
# data/scenarios/verify_heldout.yaml runs it two-way): the full-order side of the coupling effect
# (two-way minus uncoupled; docs/verification.md).
#   overtake campaign data/scenarios/verify_coupling.yaml --out DIR/coupling
#   overtake verify DIR/heldout/reference_w10_gap1.0/scenario.yaml --rom data/rom/default.h5 \
#     --fom DIR/heldout/reference_w10_gap1.0/heldout_reference_w10_gap1.0.h5 \
#     --uncoupled-fom DIR/coupling/reference_w10_gap1.0_uncoupled/coupling_reference_w10_gap1.0_uncoupled.h5
kind: campaign
name: coupling
base: paper_overtaking.yaml
parallel: 1
replicas: 1
set:
  cfd.grid: medium
  cfd.plan_view_relaxation_rate: 5
  output.snapshot_every_steps: 10
runs:
  - name: reference_w10_gap1.0_uncoupled
    set: {wind.speed: 10.0, coupling: uncoupled}
