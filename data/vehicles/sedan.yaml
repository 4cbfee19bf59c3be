# Mid-size sedan of the reference study's class: the product's default vehicle.
# Type: vehicle spec, Template: sedan (MacPherson front, multi-link rear; see docs/vehicle.md).
# Units SI; vehicle axes ISO 8855 (x forward, y left, z up).
type: vehicle
template: sedan

# Body dimensions (base reads this section; the vehicle model reads the rest).
body:
  # Length from the reference study's Reynolds number: Re = 6.846e6 at 20 m/s with air at
  # nu = 1.4607e-5 m^2/s (ISA, 15 degC) gives L = Re nu / U = 5.00 m.
  length: 5.0
  # Width, height and wheelbase: typical published values of 4.9-5.0 m sedans (e.g. Toyota Camry
  # XV70 4.885 x 1.840 x 1.445 m, wheelbase 2.825 m; Audi A6 C8 4.939 x 1.886 x 1.457 m, 2.924 m).
  width: 1.85
  height: 1.45
  wheelbase: 2.85
  # Reference study: frontal area 2.334 m^2.
  frontal_area: 2.334
  # Front overhang 0.95 m plus half the wheelbase: the reference point (centre of the four wheel
  # hubs) lies 2.375 m behind the front end.
  front_to_reference: 2.375
  # Hub height = loaded tire radius of a 225/55 R17 tire (about 0.33 m).
  reference_height: 0.33
  # The shape the CFD sees: a closed surface (body axes, origin on the ground below the reference
  # point) and its plan-view outline at half the car height (body frame at the reference point),
  # both written by scripts/make_sedan_geometry.py (docs/cfd.md).
  surface: ../geometry/sedan.stl
  outline: ../geometry/sedan_outline.csv
  # 2D-to-3D factors of that outline per grid preset, fitted by `overtake calibrate` to
  # data/aero/sedan_3d_yaw.yaml (docs/cfd.md, "2D-to-3D calibration").
  calibration_2d: ../geometry/sedan_2d3d.yaml

# --- Sprung mass --------------------------------------------------------------------------------
# Project Chrono's sedan chassis (data/vehicle/sedan/chassis/Sedan_Chassis.json: 1250 kg,
# Ixx/Iyy/Izz 222.8 / 944.1 / 1053.5 kg m^2, wheelbase 2.776 m) scaled to this car: sprung mass
# 1430 kg (a 1600 kg kerb-plus-driver mid-size sedan less 170 kg unsprung; 1500-1700 kg is the
# class of published mid-size sedan sets), inertias scaled by the mass ratio 1.144 and, for pitch
# and yaw, by the wheelbase ratio squared (2.85 / 2.776)^2 = 1.054.
# CG 0.15 m ahead of mid-wheelbase (55 % front axle load, typical of front-engined sedans) and
# 0.55 m above the road, i.e. 0.22 m above the hub height.
chassis:
  mass: 1430.0
  cg: [0.15, 0.0, 0.22]
  inertia: [255.0, 1138.0, 1270.0]

# --- Suspensions --------------------------------------------------------------------------------
# Hardpoints of the LEFT corner in body axes relative to its wheel centre at design ride height
# [m] (x forward, y left, z up); the right corner is the mirror image. Axles at +/- wheelbase/2.
#
# Front: MacPherson strut, hardpoints from Project Chrono's generic MacPhersonStrut template
# (data/vehicle/generic/suspension/MacPhersonStrut.json) re-expressed about its spindle centre
# [-0.040, 1.100, -0.026] (which moves its inner points to the sedan's 1.6 m track). One change:
# the inner tie-rod point is 45 mm higher than Chrono's (z -0.033 -> 0.012), which takes the bump
# steer from 3.3 deg to 0.2 deg over +/- 50 mm of travel (a design step, not a published value).
# Unsprung mass: Chrono's upright 20 kg + spindle 1.1 kg + wheel 13.2 kg (Sedan_Wheel.json) + a
# 10.7 kg 245/40 R18 tire; spin inertia: wheel + tire about the axle.
front_suspension:
  template: macpherson
  half_track: 0.80
  unsprung_mass: 45.0
  spin_inertia: 1.2
  hardpoints:
    lower_arm_front: [0.260, -0.580, -0.130]
    lower_arm_rear: [-0.260, -0.593, -0.111]
    lower_arm_outer: [0.018, -0.159, -0.148]
    strut_top: [-0.075, -0.315, 0.605]
    strut_lower: [-0.034, -0.247, 0.275]
    tie_rod_inner: [-0.260, -0.580, 0.012]
    tie_rod_outer: [-0.197, -0.205, 0.010]
  # Rates chosen for a 1.25 Hz front ride frequency and about 0.3 of critical damping (typical
  # comfort-oriented sedan values, e.g. Milliken & Milliken, Race Car Vehicle Dynamics, ch. 16).
  spring: {rate: 28000.0}
  damper: {damping: 2800.0}
  anti_roll_bar: {rate: 22000.0}
  bump_stop: {clearance: 0.07, rate: 200000.0}

# Rear: multi-link (upper A-arm, lateral link, trailing link, toe link), hardpoints from Project
# Chrono's sedan (data/vehicle/sedan/suspension/Sedan_MultiLink.json) re-expressed about its
# spindle centre [0, 0.80, 0]. Chrono mounts the spring and shock on the trailing link, 0.18 m
# ahead of the hub; carried over to the wheel carrier those points give a strongly falling motion
# ratio (0.82 to 0.61 over +/- 50 mm). Here the coil-over acts on the carrier just inboard of the
# rim, nearly vertical, for a near-constant motion ratio (our choice, see docs/vehicle.md).
# Unsprung mass: Chrono's upright 3.2 kg + spindle 1.1 kg + half the links 11 kg + wheel 13.2 kg +
# tire 10.7 kg, rounded.
rear_suspension:
  template: multilink
  half_track: 0.80
  unsprung_mass: 40.0
  spin_inertia: 1.2
  hardpoints:
    upper_arm_front: [0.060, -0.403, 0.082]
    upper_arm_rear: [-0.157, -0.442, 0.062]
    upper_arm_outer: [0.056, -0.086, 0.151]
    lateral_inner: [0.036, -0.612, -0.133]
    lateral_outer: [0.029, -0.108, -0.093]
    trailing_inner: [0.723, -0.351, -0.072]
    trailing_outer: [0.000, -0.086, -0.156]
    toe_link_inner: [-0.257, -0.630, -0.116]
    toe_link_outer: [-0.144, -0.088, -0.056]
    spring_chassis: [0.000, -0.180, 0.300]
    spring_carrier: [0.000, -0.120, -0.100]
    damper_chassis: [0.030, -0.190, 0.320]
    damper_carrier: [0.030, -0.130, -0.100]
  # 1.40 Hz rear ride frequency (rear stiffer than front in ride frequency: flat ride), 0.3 of
  # critical damping.
  spring: {rate: 26000.0}
  damper: {damping: 2400.0}
  anti_roll_bar: {rate: 9000.0}
  bump_stop: {clearance: 0.07, rate: 200000.0}

# --- Steering -----------------------------------------------------------------------------------
# Rack-and-pinion: rack travel per steering-wheel radian, set for an overall ratio of about
# 15.5 at the centre (mid-size sedans: 14-17). The model reports the ratio its kinematics give.
steering:
  rack_per_steering_rad: 0.0125
  max_rack_travel: 0.075
  # Steering compliance: torsional stiffness between the held steering wheel and the rack, at the
  # steering wheel [N m/rad]. 115 N m/rad = 2.0 N m/deg, of the order of the torsion bar of a
  # power-steering torque sensor (the assistance is not modelled). Equivalent K&C figure: 0.42 deg
  # of road-wheel steer per 100 N m of parallel aligning moment on each front wheel. It brings the
  # understeer gradient from 0.77 (rigid) to 2.17 deg/g, inside the 1-4 deg/g of mid-size sedans
  # (docs/vehicle.md, "Steering compliance").
  column_stiffness: 115.0

# --- Tires --------------------------------------------------------------------------------------
# PAC2002 set of Project Chrono's sedan, 245/40 R18 (see the header of the file).
tire:
  file: ../tires/sedan_pac2002.tir
  measured_friction: 1.0

# --- Drive: PI speed controller on the rear axle (Chrono's sedan driveline is rear-wheel drive,
# Sedan_Driveline2WD.json). Gains: 3000 N m per m/s is 9 kN of tractive force per m/s at the
# rolling radius, a speed-error time constant of about 0.2 s, integral time 1 s: the speed is
# held as the reference study imposed it.
drive:
  speed_gain: 3000.0
  integral_gain: 3000.0
  max_torque: 3000.0

driver:
  max_steering_wheel_angle: 3.0
  steering_rate_limit: 10.0

integrator:
  # The largest step: an exchange step is split into equal sub-steps no longer than this. The
  # full order and the model exchange every 1 ms (one 1 ms step); the runtime's faster path
  # exchanges every 4 ms (one 4 ms step). This car's eigenvalues have |lambda| <= 103 1/s, so
  # |h lambda| <= 0.41 at 4 ms, where Heun's |R| stays below 1 for every mode from 5 m/s up
  # (docs/vehicle.md).
  max_step: 0.004
  # Heun's two-stage table: two right-hand-side evaluations per step instead of Kutta RK3's three.
  # At 1 ms it stays within 1.4e-8 rad of yaw (20 m/s) and 4.7e-8 rad (5 m/s) of RK4 at 0.1 ms on a
  # 2000 N side-force step; this car's eigenvalues lie within |h lambda| <= 0.11 (docs/vehicle.md).
  method: rk2
