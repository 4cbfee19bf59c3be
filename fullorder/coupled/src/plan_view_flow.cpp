#include "plan_view_flow.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

// Flow solver in the grid frame: air at rest in the ground frame plus the crosswind.
cfd::FlowOptions PlanViewFlow::flow_options(const base::Scenario& sc, int threads, double frame_speed) {
  cfd::FlowOptions fo = coupled::scenario_flow_options(sc, threads);
  const base::WindOptions& w = sc.overtaking.wind;
  // The mean crosswind sets the inflow and outflow sides (and the inflow turbulence); a wind that
  // changes in time or along the road enters as the ambient wind, evaluated from the scenario's
  // own field (base::CrosswindField, the runtime's) at the road position and time.
  const Eigen::Vector2d mean = w.speed * Eigen::Vector2d(std::cos(w.blows_toward_rad), std::sin(w.blows_toward_rad));
  fo.freestream = mean - Eigen::Vector2d(frame_speed, 0.0);
  if (w.temporal != base::WindTemporal::constant || w.zone) {
    const auto field = std::make_shared<const base::CrosswindField>(w);
    fo.ambient_wind = [field](double x, double t) { return field->velocity(x, 0.0, t); };
    fo.ambient_frame_speed = frame_speed;
  }
  return fo;
}

void PlanViewFlow::check_time_step(const base::Scenario& sc) {
  const double frame_speed = coupled::overtaking_frame_speed(sc.overtaking);
  const double h = coupled::overtaking_cell_size(sc.cfd.grid);
  const cfd::FlowOptions options = flow_options(sc, 1, frame_speed);
  double vmax = 0.0;
  for (const auto& c : sc.overtaking.cars) vmax = std::max(vmax, std::hypot(c.speed - frame_speed, 0.0));
  // Courant number as the solver measures it, (|u|/dx + |v|/dy) dt, with 30 % of speed-up beside the cars.
  const double speeds = 1.3 * (std::fabs(options.freestream.x()) + std::fabs(options.freestream.y()) + vmax);
  const double courant = speeds * sc.time.step / h;
  if (courant > 0.9 * options.max_courant)
    throw base::InputError(sc.source_file.string(), "time.step",
                           "a Courant number of about " + std::to_string(courant) + " on the '" + sc.cfd.grid +
                               "' grid: use time.step <= " + std::to_string(0.9 * options.max_courant * h / speeds));
}

PlanViewFlow::PlanViewFlow(const base::Scenario& sc, int threads, std::span<const exchange::AeroInput> initial,
                           std::vector<base::TwoDToThreeD> factors)
    : frame_speed_(coupled::overtaking_frame_speed(sc.overtaking)),
      h_(coupled::overtaking_cell_size(sc.cfd.grid)),
      min_substeps_(sc.time.min_flow_substeps),
      options_(flow_options(sc, threads, frame_speed_)),
      flow_(coupled::overtaking_grid(sc.overtaking, sc.cfd.grid, sc.time.duration, frame_speed_), options_),
      substeps_(std::max(4, sc.time.min_flow_substeps)),  // the impulsive start
      dt_(sc.time.step) {
  check_time_step(sc);
  const base::OvertakingOptions& ot = sc.overtaking;
  OVERTAKE_CHECK(initial.size() == ot.cars.size() && factors.size() == ot.cars.size(), "one pose and one set of factors per car");
  cars_.resize(ot.cars.size());
  out_.resize(ot.cars.size());
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const base::CarOptions& c = ot.cars[i];
    Body& b = cars_[i];
    if (c.body.outline_file.empty())
      throw base::InputError(c.vehicle_file.string(), "body.outline", "the CFD needs the car's plan-view outline file");
    b.outline = cfd::Outline::load(c.body.outline_file);
    check_outline(b.outline, c);
    b.stations = stations_of(b.outline);
    b.factors = factors[i];
    b.body = c.body;
    const base::CarPose& p = initial[i].pose;
    b.prev_vx = p.velocity.x();
    b.prev_vy = p.velocity.y();
    b.prev_r = p.yaw_rate;
    cfd::BodyState s;
    s.position = Eigen::Vector2d(p.position.x(), p.position.y());
    s.yaw = p.yaw;
    s.velocity = Eigen::Vector2d(p.velocity.x() - frame_speed_, p.velocity.y());
    s.yaw_rate = p.yaw_rate;
    flow_.add_body(b.outline, s);
  }
  flow_.initialize_ambient();
}

void PlanViewFlow::place(double t1, std::span<const exchange::AeroInput> cars) {
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    Body& c = cars_[i];
    const base::CarPose& p = cars[i].pose;
    c.x = p.position.x();
    c.y = p.position.y();
    c.yaw = p.yaw;
    c.vx = p.velocity.x();
    c.vy = p.velocity.y();
    c.dynamic_pressure = cars[i].features.dynamic_pressure;
    cfd::BodyState b;
    b.position = Eigen::Vector2d(c.x - frame_speed_ * t1, c.y);
    b.yaw = c.yaw;
    b.velocity = Eigen::Vector2d(c.vx - frame_speed_, c.vy);
    b.yaw_rate = p.yaw_rate;
    b.acceleration = Eigen::Vector2d((c.vx - c.prev_vx) / dt_, (c.vy - c.prev_vy) / dt_);
    b.yaw_acceleration = (p.yaw_rate - c.prev_r) / dt_;
    c.prev_vx = c.vx;
    c.prev_vy = c.vy;
    c.prev_r = p.yaw_rate;
    flow_.set_body_state(i, b);
  }
}

void PlanViewFlow::advance(double t1) {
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
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const Body& c = cars_[i];
    const cfd::BodyLoads& l = flow_.loads(i);
    const double cy = std::cos(c.yaw), sy = std::sin(c.yaw);
    const Eigen::Vector2d f_body(cy * l.force.x() + sy * l.force.y(), -sy * l.force.x() + cy * l.force.y());
    const base::TwoDToThreeD& h3 = c.factors;
    base::AeroLoads& loads = out_[i].loads;
    loads.force = Eigen::Vector3d(h3.drag_height * f_body.x(), h3.side_height * f_body.y(), 0.0);
    loads.moment = Eigen::Vector3d(-loads.force.y() * (h3.roll_centre_height - c.body.reference_height), 0.0,
                                   h3.yaw_moment_height * l.moment + h3.yaw_moment_lever * loads.force.y());
    out_[i].coefficients = base::to_coefficients(loads, std::max(c.dynamic_pressure, 1e-9), c.body.frontal_area, c.body.wheelbase);
  }
}

void PlanViewFlow::sample(std::size_t car, double t1, const io::SnapshotBox& box, io::CarSnapshot& s) const {
  const Body& c = cars_[car];
  const auto nx = static_cast<std::size_t>(box.shape[0]), ny = static_cast<std::size_t>(box.shape[1]);
  s.mask.resize(nx * ny);
  s.u.resize(nx * ny);
  s.v.resize(nx * ny);
  s.p.resize(nx * ny);
  s.surface_pressure.resize(kStations);
  const double cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  const Eigen::Vector2d origin(c.x - frame_speed_ * t1, c.y);
  const Eigen::Vector2d car_velocity(c.vx - frame_speed_, c.vy);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t k = 0; k < nx; ++k) {
      const Eigen::Vector2d local(box.origin[0] + (static_cast<double>(k) + 0.5) * box.spacing[0],
                                  box.origin[1] + (static_cast<double>(j) + 0.5) * box.spacing[1]);
      const Eigen::Vector2d x = origin + Eigen::Vector2d(cy * local.x() - sy * local.y(), sy * local.x() + cy * local.y());
      const std::size_t idx = j * nx + k;
      const bool solid = flow_.inside_body(x);
      const Eigen::Vector2d rel = flow_.velocity_at(x) - car_velocity;
      s.mask[idx] = solid ? 0 : 1;
      s.u[idx] = solid ? 0.0f : static_cast<float>(cy * rel.x() + sy * rel.y());
      s.v[idx] = solid ? 0.0f : static_cast<float>(-sy * rel.x() + cy * rel.y());
      s.p[idx] = solid ? 0.0f : static_cast<float>(flow_.pressure_at(x));
    }
  for (int m = 0; m < kStations; ++m) {
    // Sample 1.5 cells outside the outline along the local normal.
    const Eigen::Vector2d p0(c.stations(m, 0), c.stations(m, 1));
    const Eigen::Vector2d p1(c.stations((m + 1) % kStations, 0), c.stations((m + 1) % kStations, 1));
    const Eigen::Vector2d tangent = (p1 - p0).normalized();
    const Eigen::Vector2d normal(tangent.y(), -tangent.x());  // outward for a counter-clockwise outline
    const Eigen::Vector2d local = p0 + 1.5 * h_ * normal;
    const Eigen::Vector2d x = origin + Eigen::Vector2d(cy * local.x() - sy * local.y(), sy * local.x() + cy * local.y());
    s.surface_pressure[static_cast<std::size_t>(m)] = static_cast<float>(flow_.pressure_at(x));
  }
}

std::array<double, 3> PlanViewFlow::previous_rates(std::size_t car) const {
  const Body& c = cars_[car];
  return {c.prev_vx, c.prev_vy, c.prev_r};
}

void PlanViewFlow::restore(const cfd::FlowCheckpoint& flow, std::span<const std::array<double, 3>> previous_rates, int substeps,
                           double courant, long total_substeps) {
  flow_.restore(flow);  // std::invalid_argument when it does not fit
  OVERTAKE_CHECK(previous_rates.size() == cars_.size(), "one set of previous rates per car");
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    cars_[i].prev_vx = previous_rates[i][0];
    cars_[i].prev_vy = previous_rates[i][1];
    cars_[i].prev_r = previous_rates[i][2];
  }
  substeps_ = substeps;
  courant_ = courant;
  total_substeps_ = total_substeps;
}

}  // namespace overtake::coupled
