# The 3D runs of the default model's fidelity correction (docs/rom.md, "Multi-fidelity"): the
# reference scenario in 3D on the coarse grid at five points of what the correction depends on,
# the crosswind (speed and side, hence the apparent yaw) and the lateral gap: the four corners of
# 6-14 m/s and 0.75-1.75 m (two with the wind from each side) and a centre at another speed pair.
# The speeds keep the reference's closing speed of 10 m/s, so each run is the reference's 4 s.
# Fixed before training; the held-out 3D runs are campaign_heldout3d.yaml.
#   overtake campaign data/scenarios/campaign_sedan3d.yaml --out DIR/sedan3d --parallel 2   # 5 runs, about 35 min each on one idle core
kind: campaign
name: sedan3d
base: paper_overtaking_3d.yaml
parallel: 1
set:
  time.end_at_contact: true
runs:
  - name: sedan3d_w6_gap0.75
    set:
      wind.speed: 6.0
      cars[1].gap: 0.75
  - name: sedan3d_w14_gap1.75
    set:
      wind.speed: 14.0
      cars[1].gap: 1.75
  - name: sedan3d_w14_opposite_gap0.75
    set:
      wind.speed: 14.0
      wind.blows_toward_deg: -90
      cars[1].gap: 0.75
  - name: sedan3d_w6_opposite_gap1.75
    set:
      wind.speed: 6.0
      wind.blows_toward_deg: -90
      cars[1].gap: 1.75
  - name: sedan3d_w10_gap1.25_v25_35
    set:
      wind.speed: 10.0
      cars[1].gap: 1.25
      cars[0].speed: 25.0
      cars[1].speed: 35.0
