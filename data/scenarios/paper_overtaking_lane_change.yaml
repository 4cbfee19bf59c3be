# An overtaking with a lane change: the reference study's cars, speeds and crosswind, but car 2
# starts behind car 1 in its lane, moves out into the left-hand lane before the pass and back
# after it, both cars with path-following drivers (preview and delay, docs/vehicle.md).
# Car 2 closes at 10 m/s, X/L rises by 2 per second: out at X/L = -4 (t = 1 s), 2.5 s each way,
# back at X/L = +2 (t = 4 s), in its lane again at t = 6.5 s (the drivers have no integral
# action: the crosswind holds each car a little to leeward of its path).
# The default model was trained on side-by-side passes: the runtime flags the steps with car 2
# still behind car 1 in its lane as outside its envelope; `overtake fom` runs the whole of it.
kind: overtaking
name: paper_overtaking_lane_change
description: Reference study's cars and wind, car 2 changing lane out before the pass and back after it

time:
  step: 0.001          # 1 ms, as the reference study
  # Until car 2 is back in its lane and settled: X/L = -6 to +9.
  duration: 7.5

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
    driver: {mode: lane_keeping}
  - name: car2
    vehicle: ../vehicles/sedan.yaml
    speed: 30.0
    x_over_L: -6.0
    y: 0.0             # behind car 1, in its lane
    driver:
      mode: lane_change
      lateral_offset: 3.5       # one lane to the left [m]
      duration: 2.5             # [s] each way
      out_at_x_over_L: -4.0
      back_at_x_over_L: 2.0

output:
  snapshot_every_steps: 10
  checkpoint_every_steps: 500
