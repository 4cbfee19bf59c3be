#include "overtaking_flow.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "overtake/base/error.hpp"
#include "overtake/base/wind.hpp"
#include "overtake/coupled/grid_presets.hpp"
#include "overtake/coupled/scenario_flow.hpp"

namespace overtake::coupled {

namespace {

constexpr int kMaxSubsteps = 16;

// Stations equally spaced in arc length along the outline, counter-clockwise from the foremost point.
Eigen::MatrixXd stations_of(const cfd::Outline& o) {
  const std::vector<Eigen::Vector2d> st = o.stations(kStations);
  Eigen::MatrixXd out(kStations, 2);
  for (int n = 0; n < kStations; ++n) out.row(n) = st[static_cast<std::size_t>(n)].transpose();
  return out;
}

// The outline must be the car's: its plan-view extents within 10 % of the spec's length and
// width (a mid-height section is a little shorter than the car: the sedan's is 4 % short).
void check_outline(const cfd::Outline& o, const base::CarOptions& c) {
  const Eigen::Vector2d extent = o.upper() - o.lower();
  const double length = extent.x(), width = extent.y();
  if (std::fabs(length - c.body.length) > 0.1 * c.body.length || std::fabs(width - c.body.width) > 0.1 * c.body.width)
    throw base::InputError(c.vehicle_file.string(), "body.outline",
                           "the outline " + c.body.outline_file.string() + " is " + std::to_string(length) + " m long and " +
                               std::to_string(width) + " m wide, the spec's body " + std::to_string(c.body.length) + " by " +
                               std::to_string(c.body.width) + " m (more than 10 % apart: another vehicle's outline?)");
}

// The surface must be the car's: closed, and its extents those of the spec within 10 % (a surface
// in millimetres is a thousand times too large).
cfd::Surface load_car_surface(const base::CarOptions& c) {
  if (c.body.surface_file.empty())
    throw base::InputError(c.vehicle_file.string(), "body.surface",
                           "a 3D run needs the car's closed surface (an STL file" +
                               std::string(c.body.outline_file.empty() ? "" : "; the spec names only the plan-view outline " + c.body.outline_file.string()) +
                               ")");
  cfd::Surface s = cfd::Surface::load_stl(c.body.surface_file);
  if (const std::size_t open = s.open_edges(); open > 0)
    throw base::InputError(c.body.surface_file.string(), "",
                           "the surface is not closed (" + std::to_string(open) + " open edges): the 3D flow needs a watertight surface "
                           "(check it with `overtake geometry`)");
  const Eigen::Vector3d extent = s.upper() - s.lower();
  const double length = extent.x();
  if (std::fabs(length - c.body.length) > 0.1 * c.body.length) {
    const double ratio = length / c.body.length;
    const std::string hint = ratio > 500.0 && ratio < 2000.0 ? " (millimetres? the surface must be in metres)" : " (another vehicle's surface?)";
    throw base::InputError(c.body.surface_file.string(), "",
                           "the surface is " + std::to_string(length) + " m long, the spec's body (" + c.vehicle_file.string() + ") " +
                               std::to_string(c.body.length) + " m" + hint);
  }
  if (std::fabs(extent.y() - c.body.width) > 0.1 * c.body.width || std::fabs(s.upper().z() - c.body.height) > 0.1 * c.body.height)
    throw base::InputError(c.body.surface_file.string(), "",
                           "the surface is " + std::to_string(extent.y()) + " m wide and " + std::to_string(s.upper().z()) +
                               " m high, the spec's body " + std::to_string(c.body.width) + " by " + std::to_string(c.body.height) +
                               " m (more than 10 % apart)");
  return s;
}

// Memory the solver takes per cell of a 3D grid [bytes]: the fields, their ghost layers, the
// pressure solver's work arrays and the bodies' rasters. Measured: 491 bytes per cell (the peak
// resident size of the reference scenario's coarse 3D run, 214 MB on 0.44 M cells), with 12 % margin.
constexpr double kBytesPerCell3d = 550.0;

double machine_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// The cars must not overlap at the start; in 3D they must start at least a cell apart (two
// surfaces' forcing bands would merge; the plan view's contact tests start them closer).
void check_start_apart(const base::Scenario& sc, std::span<const exchange::AeroInput> initial, double h) {
  if (sc.cfd.dimension != 3) h = 0.0;
  const base::OvertakingOptions& ot = sc.overtaking;
  for (std::size_t a = 0; a < ot.cars.size(); ++a)
    for (std::size_t b = a + 1; b < ot.cars.size(); ++b) {
      const base::CarOptions &ca = ot.cars[a], &cb = ot.cars[b];
      const double dy = std::fabs(initial[b].pose.position.y() - initial[a].pose.position.y()) - 0.5 * (ca.body.width + cb.body.width);
      const double dx = std::fabs(initial[b].pose.position.x() - initial[a].pose.position.x()) - 0.5 * (ca.body.length + cb.body.length);
      const double gap = std::max(dx, dy);
      if (gap < h)
        throw base::InputError(sc.source_file.string(), "cars[" + std::to_string(b) + "]",
                               gap < 0.0 ? "cars '" + ca.name + "' and '" + cb.name + "' overlap at the start"
                                         : "cars '" + ca.name + "' and '" + cb.name + "' start " + std::to_string(gap) +
                                               " m apart, closer than a cell of the '" + sc.cfd.grid + "' grid (" + std::to_string(h) + " m)");
    }
}

}  // namespace

// Flow solver in the grid frame: air at rest in the ground frame plus the crosswind.
cfd::FlowOptions OvertakingFlow::flow_options(const base::Scenario& sc, int threads, double frame_speed) {
  cfd::FlowOptions fo = coupled::scenario_flow_options(sc, threads);
  const base::WindOptions& w = sc.overtaking.wind;
  // The mean crosswind sets the inflow and outflow sides (and the inflow turbulence); a wind that
  // changes in time or along the road enters as the ambient wind, evaluated from the scenario's
  // own field (base::CrosswindField, the runtime's) at the road position and time.
  const Eigen::Vector2d mean = w.speed * Eigen::Vector2d(std::cos(w.blows_toward_rad), std::sin(w.blows_toward_rad));
  fo.freestream = mean - Eigen::Vector2d(frame_speed, 0.0);
  if (sc.cfd.dimension == 3) {
    // The road: a no-slip wall at rest in the ground frame, moving at -U_f in the grid frame,
    // under a slip top.
    fo.z_boundaries = {cfd::BoundaryKind::wall, cfd::BoundaryKind::slip};
    fo.wall_velocity = Eigen::Vector2d(-frame_speed, 0.0);
  }
  if (w.temporal != base::WindTemporal::constant || w.zone) {
    const auto field = std::make_shared<const base::CrosswindField>(w);
    fo.ambient_wind = [field](double x, double t) { return field->velocity(x, 0.0, t); };
    fo.ambient_frame_speed = frame_speed;
  }
  return fo;
}

void OvertakingFlow::check_time_step(const base::Scenario& sc) {
  const double frame_speed = coupled::overtaking_frame_speed(sc.overtaking);
  const double h = sc.cfd.dimension == 3 ? coupled::overtaking_cell_size_3d(sc.cfd.grid) : coupled::overtaking_cell_size(sc.cfd.grid);
  const cfd::FlowOptions options = flow_options(sc, 1, frame_speed);
  double vmax = 0.0;
  for (const auto& c : sc.overtaking.cars) vmax = std::max(vmax, std::hypot(c.speed - frame_speed, 0.0));
  // Courant number as the solver measures it, (|u|/dx + |v|/dy (+ |w|/dz)) dt, with 30 % of
  // speed-up beside the cars (3D: the ground's speed in the grid frame, and as much vertically).
  double speeds = 1.3 * (std::fabs(options.freestream.x()) + std::fabs(options.freestream.y()) + vmax);
  if (sc.cfd.dimension == 3) speeds = 1.3 * (std::max(std::fabs(options.freestream.x()), frame_speed) + 2.0 * std::fabs(options.freestream.y()) + vmax);
  const double courant = speeds * sc.time.step / h;
  if (courant > 0.9 * options.max_courant)
    throw base::InputError(sc.source_file.string(), "time.step",
                           "a Courant number of about " + std::to_string(courant) + " on the '" + sc.cfd.grid +
                               "' grid: use time.step <= " + std::to_string(0.9 * options.max_courant * h / speeds));
}

std::pair<std::size_t, double> OvertakingFlow::grid_size_3d(const base::Scenario& sc) {
  const cfd::Grid g = coupled::overtaking_grid_3d(sc.overtaking, sc.cfd.grid, sc.time.duration, coupled::overtaking_frame_speed(sc.overtaking));
  return {g.cells(), kBytesPerCell3d * static_cast<double>(g.cells())};
}

namespace {
// The 3D grid, refused before it is allocated when it would not fit in the machine's memory.
cfd::Grid checked_grid(const base::Scenario& sc, double frame_speed) {
  if (sc.cfd.dimension != 3) return coupled::overtaking_grid(sc.overtaking, sc.cfd.grid, sc.time.duration, frame_speed);
  cfd::Grid g = coupled::overtaking_grid_3d(sc.overtaking, sc.cfd.grid, sc.time.duration, frame_speed);
  const double need = kBytesPerCell3d * static_cast<double>(g.cells()), have = machine_memory_bytes();
  if (have > 0.0 && need > 0.8 * have) {
    char text[256];
    std::snprintf(text, sizeof text, "the '%s' 3D grid has %.2f M cells and needs about %.1f GiB, more than this machine's %.1f GiB allow "
                  "(80 %%): use a coarser grid or a shorter run (the grid covers the cars' paths)",
                  sc.cfd.grid.c_str(), 1e-6 * static_cast<double>(g.cells()), need / 1073741824.0, have / 1073741824.0);
    throw base::InputError(sc.source_file.string(), "cfd.grid", text);
  }
  return g;
}
}  // namespace

OvertakingFlow::OvertakingFlow(const base::Scenario& sc, int threads, std::span<const exchange::AeroInput> initial,
                               std::vector<base::TwoDToThreeD> factors)
    : three_d_(sc.cfd.dimension == 3),
      frame_speed_(coupled::overtaking_frame_speed(sc.overtaking)),
      h_(three_d_ ? coupled::overtaking_cell_size_3d(sc.cfd.grid) : coupled::overtaking_cell_size(sc.cfd.grid)),
      min_substeps_(sc.time.min_flow_substeps),
      options_(flow_options(sc, threads, frame_speed_)),
      flow_((check_time_step(sc), checked_grid(sc, frame_speed_)), options_),
      substeps_(std::max(4, sc.time.min_flow_substeps)),  // the impulsive start
      dt_(sc.time.step) {
  const base::OvertakingOptions& ot = sc.overtaking;
  OVERTAKE_CHECK(initial.size() == ot.cars.size() && factors.size() == ot.cars.size(), "one pose and one set of factors per car");
  check_start_apart(sc, initial, h_);
  cars_.resize(ot.cars.size());
  out_.resize(ot.cars.size());
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const base::CarOptions& c = ot.cars[i];
    Body& b = cars_[i];
    b.factors = factors[i];
    b.body = c.body;
    b.pose = initial[i].pose;
    if (three_d_) {
      const cfd::Surface surface = load_car_surface(c);
      b.sampling_height = 0.5 * c.body.height;
      b.outline = surface.slice(b.sampling_height, c.body.surface_file.string());
      b.stations = stations_of(b.outline);
      flow_.add_body(surface, body_state(b, 0.0, true));
    } else {
      if (c.body.outline_file.empty())
        throw base::InputError(c.vehicle_file.string(), "body.outline", "the CFD needs the car's plan-view outline file");
      b.outline = cfd::Outline::load(c.body.outline_file);
      check_outline(b.outline, c);
      b.stations = stations_of(b.outline);
      flow_.add_body(b.outline, body_state(b, 0.0, true));
    }
  }
  flow_.initialize_ambient();
}

// The body's state in the grid frame at t1 from its seen pose; its accelerations from the change
// of the rates it was given last (none at the start).
cfd::BodyState OvertakingFlow::body_state(Body& c, double t1, bool first) {
  const base::CarPose& p = c.pose;
  cfd::BodyState b;
  b.yaw = p.yaw;
  if (!three_d_) {
    b.position = Eigen::Vector2d(p.position.x() - frame_speed_ * t1, p.position.y());
    b.velocity = Eigen::Vector2d(p.velocity.x() - frame_speed_, p.velocity.y());
    b.yaw_rate = p.yaw_rate;
    if (!first) {
      b.acceleration = Eigen::Vector2d((p.velocity.x() - c.prev_vx) / dt_, (p.velocity.y() - c.prev_vy) / dt_);
      b.yaw_acceleration = (p.yaw_rate - c.prev_r) / dt_;
    }
    c.prev_vx = p.velocity.x();
    c.prev_vy = p.velocity.y();
    c.prev_r = p.yaw_rate;
    return b;
  }
  b.roll = p.roll;
  b.pitch = p.pitch;
  // The surface's origin lies reference_height below the reference point along the body's z.
  const Eigen::Matrix3d R = cfd::body_rotation(b);
  const Eigen::Vector3d down = R * Eigen::Vector3d(0.0, 0.0, c.body.reference_height);
  const Eigen::Vector3d origin = p.position - down;
  // Body rates (p, q, r) to the Euler angles' rates (Z-Y-X).
  const double sr = std::sin(p.roll), cr = std::cos(p.roll), tp = std::tan(p.pitch), cp = std::cos(p.pitch);
  const Eigen::Vector3d euler_rates(p.roll_rate + (p.pitch_rate * sr + p.yaw_rate * cr) * tp, p.pitch_rate * cr - p.yaw_rate * sr,
                                    (p.pitch_rate * sr + p.yaw_rate * cr) / cp);
  const Eigen::Vector3d omega = R * Eigen::Vector3d(p.roll_rate, p.pitch_rate, p.yaw_rate);  // grid axes
  const Eigen::Vector3d origin_velocity = p.velocity - omega.cross(down) - Eigen::Vector3d(frame_speed_, 0.0, 0.0);
  b.position = Eigen::Vector2d(origin.x() - frame_speed_ * t1, origin.y());
  b.heave = origin.z();
  b.velocity = origin_velocity.head<2>();
  b.heave_rate = origin_velocity.z();
  Eigen::Vector3d euler_accelerations = Eigen::Vector3d::Zero();
  if (!first) {
    const Eigen::Vector3d a = (origin_velocity - c.prev_origin_velocity) / dt_;
    b.acceleration = a.head<2>();
    b.heave_acceleration = a.z();
    euler_accelerations = (euler_rates - c.prev_euler_rates) / dt_;
  }
  cfd::set_euler_rates(b, euler_rates, euler_accelerations);
  c.prev_origin_velocity = origin_velocity;
  c.prev_euler_rates = euler_rates;
  return b;
}

void OvertakingFlow::place(double t1, std::span<const exchange::AeroInput> cars) {
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    Body& c = cars_[i];
    c.pose = cars[i].pose;
    c.dynamic_pressure = cars[i].features.dynamic_pressure;
    flow_.set_body_state(i, body_state(c, t1, false));
  }
}

void OvertakingFlow::advance(double t1) {
  try {
    const long step = std::lround(t1 / dt_);
    if (step == diverge_in_step_) throw cfd::DivergenceError("divergence forced in step " + std::to_string(step) + " (testing)");
    flow_.set_time_step(dt_ / substeps_);
    for (int sub = 0; sub < substeps_; ++sub) {
      const cfd::StepReport r = flow_.step();
      courant_ = r.max_courant;
      divergence_ = r.max_divergence;
    }
  } catch (const cfd::DivergenceError& e) {
    throw exchange::AeroDiverged(e.what());
  }
  if (courant_ > 0.8 && substeps_ < kMaxSubsteps) {
    substeps_ = std::min(kMaxSubsteps, static_cast<int>(std::ceil(substeps_ * courant_ / 0.6)));
  } else if (substeps_ > std::max(1, min_substeps_) && courant_ * substeps_ / (substeps_ - 1) < 0.7) {
    --substeps_;  // one sub-step fewer keeps the Courant number below 0.7
  }
  total_substeps_ += substeps_;
  if (three_d_)
    loads_3d();
  else
    loads_2d();
}

void OvertakingFlow::loads_2d() {
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const Body& c = cars_[i];
    const cfd::BodyLoads& l = flow_.loads(i);
    const double cy = std::cos(c.pose.yaw), sy = std::sin(c.pose.yaw);
    const Eigen::Vector2d f_body(cy * l.force.x() + sy * l.force.y(), -sy * l.force.x() + cy * l.force.y());
    const base::TwoDToThreeD& h3 = c.factors;
    base::AeroLoads& loads = out_[i].loads;
    loads.force = Eigen::Vector3d(h3.drag_height * f_body.x(), h3.side_height * f_body.y(), 0.0);
    loads.moment = Eigen::Vector3d(-loads.force.y() * (h3.roll_centre_height - c.body.reference_height), 0.0,
                                   h3.yaw_moment_height * l.moment + h3.yaw_moment_lever * loads.force.y());
    out_[i].coefficients = base::to_coefficients(loads, std::max(c.dynamic_pressure, 1e-9), c.body.frontal_area, c.body.wheelbase);
  }
}

// The flow's loads on each surface, grid axes about its origin, to body axes about the reference
// point (reference_height above the origin along the body's z): M_ref = M_o - d x F.
void OvertakingFlow::loads_3d() {
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const Body& c = cars_[i];
    const cfd::BodyLoads& l = flow_.loads(i);
    const Eigen::Matrix3d R = cfd::body_rotation(flow_.body_state(i));
    const Eigen::Vector3d force(l.force.x(), l.force.y(), l.force_z);
    const Eigen::Vector3d moment_origin(l.moment_xy.x(), l.moment_xy.y(), l.moment);
    const Eigen::Vector3d d = R * Eigen::Vector3d(0.0, 0.0, c.body.reference_height);
    base::AeroLoads& loads = out_[i].loads;
    loads.force = R.transpose() * force;
    loads.moment = R.transpose() * (moment_origin - d.cross(force));
    out_[i].coefficients = base::to_coefficients(loads, std::max(c.dynamic_pressure, 1e-9), c.body.frontal_area, c.body.wheelbase);
  }
}

void OvertakingFlow::sample(std::size_t car, double t1, const io::SnapshotBox& box, io::CarSnapshot& s) const {
  const Body& c = cars_[car];
  const auto nx = static_cast<std::size_t>(box.shape[0]), ny = static_cast<std::size_t>(box.shape[1]);
  s.mask.resize(nx * ny);
  s.u.resize(nx * ny);
  s.v.resize(nx * ny);
  s.p.resize(nx * ny);
  s.surface_pressure.resize(kStations);
  auto local_at = [&](std::size_t k, std::size_t j) {
    return Eigen::Vector2d(box.origin[0] + (static_cast<double>(k) + 0.5) * box.spacing[0],
                           box.origin[1] + (static_cast<double>(j) + 0.5) * box.spacing[1]);
  };
  auto station_at = [&](int m) {  // 1.5 cells outside the outline along the local normal
    const Eigen::Vector2d p0(c.stations(m, 0), c.stations(m, 1));
    const Eigen::Vector2d p1(c.stations((m + 1) % kStations, 0), c.stations((m + 1) % kStations, 1));
    const Eigen::Vector2d tangent = (p1 - p0).normalized();
    return Eigen::Vector2d(p0 + 1.5 * h_ * Eigen::Vector2d(tangent.y(), -tangent.x()));  // outward: counter-clockwise outline
  };
  // The box's points, then the stations, sampled together (across ranks each point is answered
  // by the rank that holds it: FlowSolver::sample).
  if (three_d_) {
    // The car-fixed plane at sampling_height above the ground, body axes; velocities relative to
    // the car's own motion at each point.
    const cfd::BodyState& b = flow_.body_state(car);
    const Eigen::Matrix3d R = cfd::body_rotation(b);
    const Eigen::Vector3d origin(b.position.x(), b.position.y(), b.heave);
    const Eigen::Vector3d v0(b.velocity.x(), b.velocity.y(), b.heave_rate);
    const Eigen::Vector3d omega(b.angular_velocity_xy.x(), b.angular_velocity_xy.y(), b.yaw_rate);
    s.w.resize(nx * ny);
    std::vector<Eigen::Vector3d> points;
    points.reserve(nx * ny + kStations);
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t k = 0; k < nx; ++k) {
        const Eigen::Vector2d l = local_at(k, j);
        points.push_back(origin + R * Eigen::Vector3d(l.x(), l.y(), c.sampling_height));
      }
    for (int m = 0; m < kStations; ++m) {
      const Eigen::Vector2d l = station_at(m);
      points.push_back(origin + R * Eigen::Vector3d(l.x(), l.y(), c.sampling_height));
    }
    std::vector<Eigen::Vector3d> velocity;
    std::vector<double> pressure;
    flow_.sample(points, velocity, pressure);
    for (std::size_t idx = 0; idx < nx * ny; ++idx) {
      const Eigen::Vector3d& x = points[idx];
      const Eigen::Vector3d r = x - origin;
      const bool solid = flow_.inside_body(x);
      const Eigen::Vector3d rel = R.transpose() * (velocity[idx] - v0 - omega.cross(r));
      s.mask[idx] = solid ? 0 : 1;
      s.u[idx] = solid ? 0.0f : static_cast<float>(rel.x());
      s.v[idx] = solid ? 0.0f : static_cast<float>(rel.y());
      s.w[idx] = solid ? 0.0f : static_cast<float>(rel.z());
      s.p[idx] = solid ? 0.0f : static_cast<float>(pressure[idx]);
    }
    for (int m = 0; m < kStations; ++m) s.surface_pressure[static_cast<std::size_t>(m)] = static_cast<float>(pressure[nx * ny + static_cast<std::size_t>(m)]);
    return;
  }
  const double cy = std::cos(c.pose.yaw), sy = std::sin(c.pose.yaw);
  const Eigen::Vector2d origin(c.pose.position.x() - frame_speed_ * t1, c.pose.position.y());
  const Eigen::Vector2d car_velocity(c.pose.velocity.x() - frame_speed_, c.pose.velocity.y());
  const auto to_grid = [&](const Eigen::Vector2d& local) {
    return Eigen::Vector2d(origin + Eigen::Vector2d(cy * local.x() - sy * local.y(), sy * local.x() + cy * local.y()));
  };
  std::vector<Eigen::Vector2d> points;
  points.reserve(nx * ny + kStations);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t k = 0; k < nx; ++k) points.push_back(to_grid(local_at(k, j)));
  for (int m = 0; m < kStations; ++m) points.push_back(to_grid(station_at(m)));
  std::vector<Eigen::Vector2d> velocity;
  std::vector<double> pressure;
  flow_.sample(points, velocity, pressure);
  for (std::size_t idx = 0; idx < nx * ny; ++idx) {
    const bool solid = flow_.inside_body(points[idx]);
    const Eigen::Vector2d rel = velocity[idx] - car_velocity;
    s.mask[idx] = solid ? 0 : 1;
    s.u[idx] = solid ? 0.0f : static_cast<float>(cy * rel.x() + sy * rel.y());
    s.v[idx] = solid ? 0.0f : static_cast<float>(-sy * rel.x() + cy * rel.y());
    s.p[idx] = solid ? 0.0f : static_cast<float>(pressure[idx]);
  }
  for (int m = 0; m < kStations; ++m) s.surface_pressure[static_cast<std::size_t>(m)] = static_cast<float>(pressure[nx * ny + static_cast<std::size_t>(m)]);
}

std::vector<double> OvertakingFlow::previous_rates(std::size_t car) const {
  const Body& c = cars_[car];
  if (!three_d_) return {c.prev_vx, c.prev_vy, c.prev_r};
  return {c.prev_origin_velocity.x(), c.prev_origin_velocity.y(), c.prev_origin_velocity.z(),
          c.prev_euler_rates.x(),     c.prev_euler_rates.y(),     c.prev_euler_rates.z()};
}

void OvertakingFlow::restore(const cfd::FlowCheckpoint& flow, std::span<const std::vector<double>> previous_rates, int substeps,
                             double courant, long total_substeps) {
  if (previous_rates.size() != cars_.size())
    throw std::invalid_argument("holds the previous rates of " + std::to_string(previous_rates.size()) + " cars, the run has " +
                                std::to_string(cars_.size()));
  const std::size_t n = three_d_ ? 6 : 3;
  for (const std::vector<double>& r : previous_rates)
    if (r.size() != n)
      throw std::invalid_argument("holds " + std::to_string(r.size()) + " previous rates per car, a " + (three_d_ ? "3D" : "2D") +
                                  " run " + std::to_string(n) + " (a checkpoint of another dimension?)");
  flow_.restore(flow);  // std::invalid_argument when it does not fit
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const std::vector<double>& r = previous_rates[i];
    Body& c = cars_[i];
    if (three_d_) {
      c.prev_origin_velocity = Eigen::Vector3d(r[0], r[1], r[2]);
      c.prev_euler_rates = Eigen::Vector3d(r[3], r[4], r[5]);
    } else {
      c.prev_vx = r[0];
      c.prev_vy = r[1];
      c.prev_r = r[2];
    }
  }
  substeps_ = substeps;
  courant_ = courant;
  total_substeps_ = total_substeps;
}

}  // namespace overtake::coupled
