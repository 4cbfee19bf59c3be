# The reference study: Coupling analysis of transient aerodynamic and dynamic response of cars in
# overtaking under crosswinds, Eng. Appl. Comput. Fluid Mech. 14(1), 2020, 1215-1227
# (doi 10.1080/19942060.2020.1803970).
# Two identical sedans; car 1 (overtaken) at 20 m/s, car 2 (overtaking) at 30 m/s; a constant
# 10 m/s crosswind perpendicular to the road; 1 m lateral spacing; car 2 starts at X/L = -6.
# Car 2 passes on car 1's leeward side: with ISO 8855 axes it overtakes at +y and the wind blows
# toward +y (from the right-hand side of the road).
#
# This file is the same scenario with drivers: both cars keep their lanes (a preview driver,
# docs/vehicle.md). The reference study had none: its steering wheels are held fixed, as in
# paper_overtaking.yaml, so the crosswind and the other car's wake push the cars sideways and
# yaw them without a correction, and they drift metres off their lanes over the 4 s. With the
# drivers the same loads act, and the lateral displacements show what a driver must correct.
kind: overtaking
name: paper_overtaking_lane_keeping
description: Reference study with lane-keeping drivers - 20 and 30 m/s, 10 m/s crosswind, 1 m spacing, X/L from -6 to +2

time:
  step: 0.001          # 1 ms, as the reference study
  # Car 2 closes at 10 m/s: from X/L = -6 to X/L = +2 is 8 L / 10 m/s = 4.0 s.
  duration: 4.0

coupling: two-way      # two-way | one-way | uncoupled | forced

cfd:
  dimension: 2         # plan view at mid-height (calibrated to 3D, docs/cfd.md)
  grid: default
  turbulence: rng_k_epsilon

air:
  density: 1.225
  kinematic_viscosity: 1.4607e-5

road:
  lane_width: 3.5
  lanes: 2
  right_edge_y: -1.75  # car 1 drives on the centre of the right-hand lane (y = 0)
  friction: 0.7        # reference study: flat road, friction 0.7

wind:
  speed: 10.0
  blows_toward_deg: 90 # toward +y: perpendicular to the road, from the right-hand side
  profile: {type: constant}

cars:
  - name: car1
    vehicle: ../vehicles/sedan.yaml
    speed: 20.0
    y: 0.0
    driver: {mode: lane_keeping}   # keeps its initial y, the right-hand lane's centre
  - name: car2
    vehicle: ../vehicles/sedan.yaml
    speed: 30.0
    x_over_L: -6.0
    gap: 1.0           # lateral gap between the facing sides [m]
    side: left
    driver: {mode: lane_keeping}   # keeps its initial y, 1 m beside car 1

output:
  snapshot_every_steps: 10
  checkpoint_every_steps: 500
