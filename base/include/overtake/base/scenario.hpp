// Scenario options: plain value types with documented SI defaults.
//
// These structs are what the physics sees; it never sees YAML. They are filled by
// scenario_io.hpp (load_scenario), which checks every value and records the effective
// configuration. Frames and signs follow docs/conventions.md: ground frame x along the road
// (direction of travel), y to the left, z up; angles in the files are degrees, in the structs
// radians where the name ends in _rad.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace overtake::base {

enum class ScenarioKind { overtaking, single_body, vehicle_only };

/// How aerodynamics and vehicle motion exchange information (see docs/conventions.md).
enum class CouplingMode {
  two_way,    ///< forces drive the vehicles, vehicle motion moves the bodies in the flow
  one_way,    ///< forces drive the vehicles; the flow sees the cars on straight prescribed paths
  uncoupled,  ///< prescribed straight motion only; forces are recorded, vehicles not simulated
  forced,     ///< prescribed sway and yaw oscillations about the straight paths
};

/// Air properties. Defaults: ISA sea level, 15 degC.
struct AirOptions {
  double density = 1.225;                ///< [kg/m^3]
  double kinematic_viscosity = 1.4607e-5;  ///< [m^2/s]
};

struct TimeOptions {
  double step = 1.0e-3;   ///< time step of the coupled exchange [s] (reference study: 1 ms)
  double duration = 0.0;  ///< simulated time [s]; required in every scenario
  /// Flow steps per exchange step at least (coupled runs; more when the Courant number asks):
  /// a finer flow step at the same exchange step, to tell the exchange lag from the flow's time error.
  int min_flow_substeps = 1;
  /// Overtaking runs: end the run (complete, shorter than `duration`) at the first step at which
  /// two cars' footprints overlap. Nothing after contact is aerodynamics (no contact model), and
  /// the overlapping bodies can make the flow diverge.
  bool end_at_contact = false;
};

/// Full-order CFD settings (the CFD module maps the preset names to grids).
enum class TurbulenceModel { rng_k_epsilon, laminar };
enum class InterfaceKernel { linear, smooth, area, markers };  ///< immersed-surface forcing (docs/cfd.md)
/// How the pressure equation is solved (docs/cfd.md, phase 4): automatic (the separable solver
/// where a side is an outflow, CHOLMOD in a closed domain), cholmod or diagonalization.
enum class PressureSolverChoice { automatic, cholmod, diagonalization };
/// 3D: the plane z = 0 below the bodies. none: free stream (slip top and bottom); wall: a no-slip
/// ground at rest in the ground frame (under a body moving through still air: the road; under a
/// fixed body in a stream: a wind tunnel's fixed floor); moving: a no-slip ground moving with the
/// stream's component along the body's x axis (the road under a car in a crosswind perpendicular
/// to it, seen from the car: a moving-belt tunnel).
enum class Ground { none, wall, moving };
struct CfdOptions {
  int dimension = 2;                 ///< 2 (plan view at mid-height) or 3
  std::string grid = "default";      ///< preset: "coarse", "medium", "default" or "fine"
  TurbulenceModel turbulence = TurbulenceModel::rng_k_epsilon;
  double inflow_turbulence_intensity = 0.01;  ///< [-] of the inflow speed
  double inflow_length_scale = 0.5;           ///< [m] turbulent length scale at the inflow
  InterfaceKernel interface_kernel = InterfaceKernel::linear;
  double interface_width_cells = 1.0;         ///< band of the solid fraction across a surface [cells]
  double marker_retraction_cells = 0.3;       ///< markers: inward shift of the markers from the outline [cells]
  int marker_passes = 3;                      ///< markers: multi-direct forcing passes per forcing
  Ground ground = Ground::none;               ///< 3D only: the plane z = 0
  PressureSolverChoice pressure_solver = PressureSolverChoice::automatic;
  /// 2D only: rate [1/s] of the fluid's relaxation toward the freestream (the plan view's exchange
  /// with the flow over the roof and under the floor; docs/cfd.md). 0: none.
  double plan_view_relaxation_rate = 0.0;
};

/// Lane geometry, for the clearance to the lane edges. y positions in the ground frame [m].
struct RoadOptions {
  double lane_width = 3.5;      ///< [m]
  int lanes = 2;                ///< number of lanes
  double right_edge_y = -1.75;  ///< y of the right-hand road edge [m]
  double friction = 0.7;        ///< tire-road friction coefficient (reference study: 0.7)
  double left_edge_y() const { return right_edge_y + lanes * lane_width; }
};

/// Time profile of the crosswind speed, multiplied by a spatial zone and plus turbulence:
///   W(x, y, t) = zone(x) * (speed * temporal(t) + gust(t) + w_turb(x, y, t))
enum class WindTemporal { constant, step, one_minus_cosine };
struct WindZoneOptions {
  double x_start = 0.0;      ///< ground x where the zone starts [m]
  double x_end = 0.0;        ///< ground x where it ends [m]
  double ramp_length = 0.0;  ///< length of the half-cosine ramp at each end [m]
};
struct TurbulentWindOptions {
  double intensity = 0.1;      ///< rms of the turbulent crosswind over the mean speed [-]
  double length_scale = 20.0;  ///< integral length scale of the von Karman spectrum [m]
  int modes = 64;              ///< number of random Fourier modes
  std::uint64_t seed = 1;      ///< the field is deterministic for a given seed
};
struct WindOptions {
  double speed = 0.0;              ///< mean crosswind speed [m/s]
  double blows_toward_rad = 1.5707963267948966;  ///< direction the wind blows toward, from ground +x, CCW [rad]
  WindTemporal temporal = WindTemporal::constant;
  double step_time = 0.0;          ///< step: time the wind switches on [s]
  double gust_start = 0.0;         ///< 1-cosine gust: start time [s]
  double gust_rise_time = 0.5;     ///< 1-cosine gust: time to its peak [s]
  double gust_amplitude = 0.0;     ///< 1-cosine gust: peak added speed [m/s]
  std::optional<WindZoneOptions> zone;
  std::optional<TurbulentWindOptions> turbulence;
};

/// Dimensions of a car body, from the "body" section of its vehicle spec file.
/// The reference point is the centre of the four wheel hubs (docs/conventions.md).
struct BodyDimensions {
  double length = 5.0;           ///< overall length L [m]
  double width = 1.85;           ///< overall width [m]
  double height = 1.45;          ///< overall height [m]
  double wheelbase = 2.85;       ///< [m], the moment reference length
  double frontal_area = 2.334;   ///< reference area A [m^2]
  double front_to_reference = 2.45;  ///< distance from the front end to the reference point along x [m]
  double reference_height = 0.31;    ///< height of the reference point (hub centre) above the ground [m]
  std::filesystem::path outline_file;  ///< plan-view outline (CSV, body frame at the reference point) for 2D CFD
  std::filesystem::path surface_file;  ///< closed surface (STL, origin on the ground below the reference point)
  std::filesystem::path calibration_file;  ///< 2D-to-3D factors of the outline (base/calibration.hpp); empty: uncalibrated
};

/// Who steers: a held steering wheel (the reference study), a steering-wheel ramp (the
/// constant-speed ramp steer of ISO 4138), a lane-keeping driver, or a driver following a
/// lane-change path out of the lane and back (docs/scenarios.md).
enum class DriverMode { fixed_steering, ramp_steer, lane_keeping, lane_change };

/// The lane-change path: the lane centre moved by `lateral_offset` over `duration` seconds from
/// `out_start`, and back over the same duration from `back_start` (if given). Each transition
/// follows y = offset (xi - sin(2 pi xi) / (2 pi)), xi in [0, 1] along the road: its curvature is
/// zero at both ends and largest at the quarter points. Times are turned into road positions with
/// the car's initial position and speed.
struct LaneChangeOptions {
  double lateral_offset = 3.5;           ///< [m], + to the left (ISO 8855 y)
  double out_start = 0.0;                ///< [s] the move out begins
  std::optional<double> back_start;      ///< [s] the move back begins; none: the car stays out
  double duration = 3.0;                 ///< [s] of each transition
};

struct DriverOptions {
  DriverMode mode = DriverMode::fixed_steering;
  double steering_wheel_angle_rad = 0.0;   ///< fixed_steering: held steering-wheel angle [rad]; ramp_steer: the angle before the ramp
  double ramp_start = 0.0;                 ///< ramp_steer: when the ramp begins [s]
  double ramp_rate_rad_s = 0.0;            ///< ramp_steer: steering-wheel rate [rad/s] (to the spec's maximum angle)
  std::optional<double> lane_centre_y;     ///< lane_keeping, lane_change: y of the lane centre line [m]; default: initial y
  double preview_time = 1.0;               ///< lane_keeping, lane_change: look-ahead time [s]
  double reaction_delay = 0.15;            ///< lane_keeping, lane_change: driver reaction delay [s]
  LaneChangeOptions lane_change;           ///< lane_change: the path
  bool hold_speed = true;                  ///< a drive torque holds the initial speed
};

/// Prescribed sway (lateral) and yaw oscillation about the straight path (coupling: forced).
struct ForcedMotionOptions {
  double sway_amplitude = 0.0;    ///< [m]
  double sway_frequency = 0.0;    ///< [Hz]
  double yaw_amplitude_rad = 0.0; ///< [rad]
  double yaw_frequency = 0.0;     ///< [Hz]
  double phase_rad = 0.0;         ///< phase of yaw relative to sway [rad]
};

struct CarOptions {
  std::string name;
  std::filesystem::path vehicle_file;   ///< vehicle spec (YAML), resolved to an absolute-ish path
  BodyDimensions body;                  ///< from the vehicle spec's "body" section
  double speed = 0.0;                   ///< initial (and held) forward speed [m/s]
  double x_over_L = 0.0;                ///< initial X/L relative to cars[0] (cars[0] itself: 0)
  double y = 0.0;                       ///< initial lateral position of the reference point [m]
  double x = 0.0;                       ///< initial ground x of the reference point [m] (derived)
  DriverOptions driver;
  ForcedMotionOptions forced;
};

struct OutputOptions {
  std::filesystem::path directory;  ///< where results go; default "out/<scenario name>"
  int snapshot_every_steps = 10;    ///< flow snapshots every N steps
  int field_every_steps = 0;        ///< full fields every N steps (0: none)
  /// single body: the surface pressure at its stations every N steps (0: none); forces.h5
  /// /surface_pressure, surface_pressure.png (fullorder/coupled/single_body.hpp)
  int surface_pressure_every_steps = 0;
  int checkpoint_every_steps = 500; ///< checkpoints every N steps
  int log_every_steps = 10;         ///< full-order runs: a line in log.txt every N steps
  int keep_checkpoints = 3;         ///< checkpoints kept
  bool plots = true;                ///< write PNG plots
};

struct OvertakingOptions {
  std::vector<CarOptions> cars;
  WindOptions wind;
  RoadOptions road;
  CouplingMode coupling = CouplingMode::two_way;
  /// Replica index (`replica: k`, default 0): the same scenario rerun with every car but the first
  /// moved sideways, away from it, by replica_gap_offset(k), a perturbation far below anything a
  /// driver or a wind tunnel controls. An ensemble of replicas gives the full-order model's answer
  /// to a scenario where its wake is chaotic (its mean) and how far single runs scatter about it.
  int replica = 0;
};

/// Lateral offset of replica k [m]: 0, +1, -1, +2, -2 mm, ... for k = 0, 1, 2, 3, 4, ...
double replica_gap_offset(int k);

/// How plots and reports name car `car`: its name, its part in the manoeuvre and its speed,
/// "car2 (overtaking, 30 m/s)", "car1 (overtaken, 20 m/s)". Overtaking: it starts behind a
/// slower car; overtaken: a faster car starts behind it (both: "overtaking and overtaken").
std::string car_label(const OvertakingOptions& ot, std::size_t car);

/// One body in a uniform stream (CFD validation cases).
enum class BodyMotion { fixed, constant_velocity, oscillation };
struct SingleBodyOptions {
  std::filesystem::path geometry_file;   ///< outline (2D) or surface (3D) file
  double reference_length = 1.0;         ///< [m] (cylinder: diameter)
  double reference_area = 1.0;           ///< [m^2] (2D: per metre span, i.e. = reference_length)
  double yaw_rad = 0.0;                  ///< fixed orientation of the body [rad]
  double stream_speed = 0.0;             ///< uniform stream speed [m/s]
  double stream_direction_rad = 0.0;     ///< direction the stream flows toward, from +x [rad]
  BodyMotion motion = BodyMotion::fixed;
  std::vector<double> velocity{0.0, 0.0};   ///< constant_velocity: body velocity [m/s] (ground x, y)
  /// oscillation: every amplitude below moves as sin(2 pi f t), in phase, about the body's rest pose
  double oscillation_amplitude = 0.0;    ///< oscillation: transverse (sway, grid y) amplitude [m]
  double oscillation_frequency = 0.0;    ///< oscillation: [Hz]
  double heave_amplitude = 0.0;          ///< oscillation, 3D only: vertical amplitude [m]
  double roll_amplitude_rad = 0.0;       ///< oscillation, 3D only: [rad]
  double pitch_amplitude_rad = 0.0;      ///< oscillation, 3D only: [rad]
  double yaw_amplitude_rad = 0.0;        ///< oscillation: about yaw_deg [rad]
};

/// A vehicle under prescribed loads at its reference point (body axes, docs/conventions.md).
/// The order is fixed (Fx..Mz = 0..5): code may index a 6-vector of loads by it.
enum class LoadComponent { Fx = 0, Fy = 1, Fz = 2, Mx = 3, My = 4, Mz = 5 };
enum class LoadShape { constant, step, ramp, sine };
struct LoadOptions {
  LoadComponent component = LoadComponent::Fy;
  LoadShape shape = LoadShape::step;
  double value = 0.0;      ///< [N] or [N m]: step size, ramp end value, sine amplitude
  double start = 0.0;      ///< [s]
  double duration = 0.0;   ///< ramp: rise time [s]; step/constant: 0 = until the end
  double frequency = 0.0;  ///< sine [Hz]
};
struct VehicleOnlyOptions {
  CarOptions car;
  RoadOptions road;
  std::vector<LoadOptions> loads;
};

struct Scenario {
  ScenarioKind kind = ScenarioKind::overtaking;
  std::string name;
  std::string description;
  std::filesystem::path source_file;   ///< the file it came from
  std::string effective_yaml;          ///< every value used, defaults included
  AirOptions air;
  TimeOptions time;
  CfdOptions cfd;
  OutputOptions output;
  OvertakingOptions overtaking;        ///< kind == overtaking
  SingleBodyOptions single_body;       ///< kind == single_body
  VehicleOnlyOptions vehicle_only;     ///< kind == vehicle_only
};

std::string to_string(ScenarioKind kind);
std::string to_string(CouplingMode mode);

}  // namespace overtake::base
