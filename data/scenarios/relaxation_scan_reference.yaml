# The reference scenario (two-way and uncoupled, 10 m/s crosswind, 1.0 m gap, medium grid) at
# plan-view relaxation rates 3 and 8 /s, beside the 5 /s runs of verify_heldout.yaml and
# verify_coupling.yaml: how the reference study's findings (REFERENCES.md: car 1's drag peak near
# X/L = 0, its side force lowest near -0.6, smaller fluctuations on car 1 coupled than uncoupled)
# and the loads move with the rate (docs/cfd.md, "The plan-view relaxation"). Needs the factors of
# relaxation_scan.yaml first.
#   overtake campaign data/scenarios/relaxation_scan_reference.yaml --out DIR --parallel 2
kind: campaign
name: relaxation_scan_reference
base: paper_overtaking.yaml
parallel: 1
replicas: 1
set:
  cfd.grid: medium
  output.snapshot_every_steps: 10
runs:
  - name: reference_relax3
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 10.0}
  - name: reference_relax8
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 10.0}
  - name: reference_relax3_uncoupled
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 10.0, coupling: uncoupled}
  - name: reference_relax8_uncoupled
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 10.0, coupling: uncoupled}
