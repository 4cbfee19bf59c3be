# A what-if sweep on the ROM: crosswind speed and lateral gap of the reference scenario with
# lane-keeping drivers, with risk maps. Every run lies inside the default ROM's training envelope
# (crosswind 6-14 m/s toward +y, gaps 0.75-1.75 m); a run that leaves it, touches or leaves the
# road is marked in the results (envelope_steps_outside, contact_time, left_road_time).
# Run with: overtake sweep data/scenarios/sweep_example.yaml
kind: sweep
name: crosswind_gap_map
base: paper_overtaking_lane_keeping.yaml
grid:
  wind.speed: [6.0, 8.0, 10.0, 12.0, 14.0]
  cars[1].gap: [0.75, 1.0, 1.25, 1.5, 1.75]
maps:
  - {x: wind.speed, y: "cars[1].gap", metric: min_clearance}
  - {x: wind.speed, y: "cars[1].gap", metric: peak_yaw_rate}
