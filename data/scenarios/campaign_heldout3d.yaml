# Held-out 3D runs of the default model's fidelity correction, fixed before training: the
# reference scenario itself and one with the crosswind from the other side at another speed pair,
# each with a replica 1 mm apart in car 2's initial gap (`replica: 1`): the 3D full order's own
# noise floor, since its wake has no relaxation (docs/verification.md).
#   overtake campaign data/scenarios/campaign_heldout3d.yaml --out DIR/heldout3d --parallel 2   # 4 runs, about 35 min each on one idle core
#   overtake verify --campaign data/scenarios/campaign_heldout3d.yaml --rom data/rom/default.h5 --fom-dir DIR/heldout3d
kind: campaign
name: heldout3d
base: paper_overtaking_3d.yaml
parallel: 1
replicas: 2
set:
  time.end_at_contact: true
runs:
  - name: heldout3d_reference
    set:
      wind.speed: 10.0
  - name: heldout3d_w12_opposite_gap1.25_v25_35
    set:
      wind.speed: 12.0
      wind.blows_toward_deg: -90
      cars[1].gap: 1.25
      cars[0].speed: 25.0
      cars[1].speed: 35.0
