# The sedan alone over yaw on the medium grid with the plan-view relaxation of the training
# campaign (cfd.plan_view_relaxation_rate: 5, docs/cfd.md "The plan-view relaxation"): the same
# eleven angles as calibration_yaw.yaml (W = 20 tan(psi), psi from -30 to 30 deg), whose factors
# and car-alone curve sit in the calibration file under "medium+relaxation5" (2 min per angle on
# a free core) and "default+relaxation5" (7 min per angle):
#   overtake campaign data/scenarios/calibration_yaw_relaxed.yaml --out DIR --parallel 2
#   overtake calibrate DIR/manifest.txt --reference data/aero/sedan_3d_yaw.yaml \
#       --out data/geometry/sedan_2d3d.yaml --update          # keeps the other grids' factors
kind: campaign
name: calibration_yaw_relaxed
base: sedan_alone.yaml
parallel: 1
set:
  cfd.plan_view_relaxation_rate: 5
runs:
  - name: medium_yawm30
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 11.5470, wind.blows_toward_deg: -90}
  - name: medium_yawm20
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 7.2794, wind.blows_toward_deg: -90}
  - name: medium_yawm10
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 3.5265, wind.blows_toward_deg: -90}
  - name: medium_yawm05
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 1.7498, wind.blows_toward_deg: -90}
  - name: medium_yaw0
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 0.0000, wind.blows_toward_deg: 90}
  - name: medium_yawp05
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 1.7498, wind.blows_toward_deg: 90}
  - name: medium_yawp10
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 3.5265, wind.blows_toward_deg: 90}
  - name: medium_yawp15
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 5.3590, wind.blows_toward_deg: 90}
  - name: medium_yawp20
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 7.2794, wind.blows_toward_deg: 90}
  - name: medium_yawp25
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 9.3262, wind.blows_toward_deg: 90}
  - name: medium_yawp30
    set: {cfd.grid: medium, time.step: 0.001, wind.speed: 11.5470, wind.blows_toward_deg: 90}
  - name: default_yawm30
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 11.5470, wind.blows_toward_deg: -90}
  - name: default_yawm20
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 7.2794, wind.blows_toward_deg: -90}
  - name: default_yawm10
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 3.5265, wind.blows_toward_deg: -90}
  - name: default_yawm05
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 1.7498, wind.blows_toward_deg: -90}
  - name: default_yaw0
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 0.0000, wind.blows_toward_deg: 90}
  - name: default_yawp05
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 1.7498, wind.blows_toward_deg: 90}
  - name: default_yawp10
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 3.5265, wind.blows_toward_deg: 90}
  - name: default_yawp15
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 5.3590, wind.blows_toward_deg: 90}
  - name: default_yawp20
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 7.2794, wind.blows_toward_deg: 90}
  - name: default_yawp25
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 9.3262, wind.blows_toward_deg: 90}
  - name: default_yawp30
    set: {cfd.grid: default, time.step: 0.001, wind.speed: 11.5470, wind.blows_toward_deg: 90}
