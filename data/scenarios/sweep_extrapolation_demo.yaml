# An extrapolation demonstration, not a result to trust: crosswind speed from 0 to 20 m/s and
# directions of +-60 and +-90 deg, with risk maps. The default ROM was trained at 6-14 m/s
# (docs/rom.md, `overtake model info data/rom/default.h5`): 19 of these 20 runs leave its training
# envelope, and the sweep says so (column envelope_steps_outside), as it says which runs touch
# (contact_time, where they end) and leave the road (left_road_time).
# Run with: overtake sweep data/scenarios/sweep_extrapolation_demo.yaml
kind: sweep
name: crosswind_extrapolation
base: paper_overtaking.yaml
grid:
  wind.speed: [0.0, 5.0, 10.0, 15.0, 20.0]
  wind.blows_toward_deg: [-90, -60, 60, 90]
maps:
  - {x: wind.speed, y: wind.blows_toward_deg, metric: min_clearance}
  - {x: wind.speed, y: wind.blows_toward_deg, metric: peak_yaw_rate}
