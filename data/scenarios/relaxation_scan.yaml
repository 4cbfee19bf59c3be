# The plan-view relaxation rate scanned (docs/cfd.md, "The plan-view relaxation": the rate is
# chosen, not fitted, and the loads depend on it): the sedan alone over yaw on the medium grid at
# 3 and 8 /s beside the shipped 5 /s, the same eleven angles as calibration_yaw_relaxed.yaml, so
# that each rate has its own 2D-to-3D factors ("medium+relaxation3", "medium+relaxation8" in the
# calibration file); then the reference scenario at each rate (relaxation_scan_reference.yaml).
#   overtake campaign data/scenarios/relaxation_scan.yaml --out DIR --parallel 2      # 22 runs, about 2 min each
#   overtake calibrate DIR/manifest.txt --reference data/aero/sedan_3d_yaw.yaml \
#       --out data/geometry/sedan_2d3d.yaml --update                                # adds the two keys
kind: campaign
name: relaxation_scan
base: sedan_alone.yaml
parallel: 1
set:
  cfd.grid: medium
  time.step: 0.001
runs:
  - name: medium_relax3_yawm30
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 11.5470, wind.blows_toward_deg: -90}
  - name: medium_relax3_yawm20
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 7.2794, wind.blows_toward_deg: -90}
  - name: medium_relax3_yawm10
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 3.5265, wind.blows_toward_deg: -90}
  - name: medium_relax3_yawm05
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 1.7498, wind.blows_toward_deg: -90}
  - name: medium_relax3_yaw0
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 0.0000, wind.blows_toward_deg: 90}
  - name: medium_relax3_yawp05
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 1.7498, wind.blows_toward_deg: 90}
  - name: medium_relax3_yawp10
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 3.5265, wind.blows_toward_deg: 90}
  - name: medium_relax3_yawp15
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 5.3590, wind.blows_toward_deg: 90}
  - name: medium_relax3_yawp20
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 7.2794, wind.blows_toward_deg: 90}
  - name: medium_relax3_yawp25
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 9.3262, wind.blows_toward_deg: 90}
  - name: medium_relax3_yawp30
    set: {cfd.plan_view_relaxation_rate: 3, wind.speed: 11.5470, wind.blows_toward_deg: 90}
  - name: medium_relax8_yawm30
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 11.5470, wind.blows_toward_deg: -90}
  - name: medium_relax8_yawm20
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 7.2794, wind.blows_toward_deg: -90}
  - name: medium_relax8_yawm10
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 3.5265, wind.blows_toward_deg: -90}
  - name: medium_relax8_yawm05
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 1.7498, wind.blows_toward_deg: -90}
  - name: medium_relax8_yaw0
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 0.0000, wind.blows_toward_deg: 90}
  - name: medium_relax8_yawp05
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 1.7498, wind.blows_toward_deg: 90}
  - name: medium_relax8_yawp10
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 3.5265, wind.blows_toward_deg: 90}
  - name: medium_relax8_yawp15
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 5.3590, wind.blows_toward_deg: 90}
  - name: medium_relax8_yawp20
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 7.2794, wind.blows_toward_deg: 90}
  - name: medium_relax8_yawp25
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 9.3262, wind.blows_toward_deg: 90}
  - name: medium_relax8_yawp30
    set: {cfd.plan_view_relaxation_rate: 8, wind.speed: 11.5470, wind.blows_toward_deg: 90}
