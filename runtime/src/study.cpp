#include "overtake/runtime/study.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "overtake/base/elementary.hpp"
#include "overtake/base/error.hpp"
#include "overtake/vehicle/io/run_io.hpp"
#include "overtake/vehicle/io/spec_io.hpp"

namespace overtake::runtime {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The planar state from the vehicle's raw ODE state (layout: fullorder/vehicle/src/dynamics/model.hpp:
// position [0..2], Euler angles roll, pitch, yaw [3..5] (Z-Y-X), body velocity u, v, w [6..8], body
// rates p, q, r [9..11]). Vehicle::outputs() gives the same numbers but evaluates the whole model
// for its diagnostics, which would cost a third of a vehicle step; the test compares the two.
void from_vehicle_state(const std::array<double, vehicle::Vehicle::kStateSize>& y, base::CarPlanarState& s, double& roll, double& pitch) {
  const double phi = y[3], theta = y[4], psi = y[5], u = y[6], v = y[7], w = y[8];
  double sf, cf, st, ct, sp, cp;
  numerics::sin_cos(phi, sf, cf);
  numerics::sin_cos(theta, st, ct);
  numerics::sin_cos(psi, sp, cp);
  s.x = y[0];
  s.y = y[1];
  s.yaw = psi;
  s.vx = cp * ct * u + (cp * st * sf - sp * cf) * v + (cp * st * cf + sp * sf) * w;
  s.vy = sp * ct * u + (sp * st * sf + cp * cf) * v + (sp * st * cf - cp * sf) * w;
  s.yaw_rate = y[11];
  roll = phi;
  pitch = theta;
}

void copy_kinematics(const base::CarPlanarState& from, base::CarPlanarState& to) {
  to.x = from.x;
  to.y = from.y;
  to.yaw = from.yaw;
  to.vx = from.vx;
  to.vy = from.vy;
  to.yaw_rate = from.yaw_rate;
}

// Footprint clearance of two cars (StudySummary::min_clearance), from their extents.
double clearance(const base::CarPlanarState& a, const base::CarPlanarState& b, const base::FootprintExtent& ea,
                 const base::FootprintExtent& eb) {
  const double dx = std::max(ea.lo_x - eb.hi_x, eb.lo_x - ea.hi_x);
  const double dy = base::lateral_gap(a, b, ea, eb);
  if (dx <= 0.0) return dy;
  return std::hypot(dx, std::max(dy, 0.0));
}

}  // namespace

const vehicle::VehicleSpec& SpecCache::get(const std::filesystem::path& vehicle_file) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = specs_[vehicle_file.string()];
  if (!slot) slot = std::make_unique<vehicle::VehicleSpec>(vehicle::load_vehicle_spec(vehicle_file));
  return *slot;
}

std::vector<std::string> EnvelopeReport::describe() const {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < cars.size(); ++i) {
    std::string line;
    for (std::size_t k = 0; k < base::kFeatureCount; ++k) {
      if (steps_outside[i][k] == 0) continue;
      line += (line.empty() ? "" : ", ") + std::string(base::kFeatureColumns[k]) + " on " + std::to_string(steps_outside[i][k]) +
              " of " + std::to_string(steps) + " steps";
    }
    if (!line.empty()) lines.push_back(cars[i] + ": " + line);
  }
  return lines;
}

struct RomStudy::Car {
  const base::CarOptions* options = nullptr;
  std::unique_ptr<vehicle::Vehicle> model;  // absent when uncoupled or forced
  rom::RomState rom;
  base::AeroLoads loads;  // of the last ROM step, body axes at the reference point
  base::AeroCoefficients coefficients;
  base::FeatureRow features{};
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();
  double roll = 0.0, pitch = 0.0;
};

RomStudy::RomStudy(const base::Scenario& scenario, const rom::Model& model, const StudyOptions& options)
    : scenario_(scenario), model_(model), options_(options), wind_(scenario.overtaking.wind) {
  const std::string file = scenario_.source_file.string();
  if (scenario_.kind != base::ScenarioKind::overtaking)
    throw base::InputError(file, "kind", "the ROM runtime runs overtaking scenarios (got '" + base::to_string(scenario_.kind) + "')");
  const base::OvertakingOptions& ot = scenario_.overtaking;
  const std::size_t n = ot.cars.size();
  if (n == 0) throw base::InputError(file, "cars", "no cars");
  if (n > model_.cars.size())
    throw base::InputError(file, "cars",
                           "the scenario has " + std::to_string(n) + " cars but the ROM was trained for " +
                               std::to_string(model_.cars.size()) + " (cars are matched to model car slots by their index)");
  if (n > 1)
    for (std::size_t i = 0; i < n; ++i)
      if (!(model_.cars[i].envelope.max[base::kHasPartner] > 0.5))
        throw base::InputError(file, "cars[" + std::to_string(i) + "]",
                               "the ROM's car slot " + std::to_string(i) + " ('" + model_.cars[i].name +
                                   "') was trained without a partner car, so it has no interaction inputs");
  dt_ = scenario_.time.step;
  if (!(std::fabs(dt_ - model_.time_step) <= 1e-9 * std::max(1.0, model_.time_step)))
    throw base::InputError(file, "time.step",
                           std::to_string(dt_) + " s, but the ROM's unsteady part was identified at " + std::to_string(model_.time_step) +
                               " s: set time.step to the model's step");
  total_steps_ = std::lround(scenario_.time.duration / dt_);
  L_ = ot.cars.front().body.length;

  const bool simulate = ot.coupling == base::CouplingMode::two_way || ot.coupling == base::CouplingMode::one_way;
  cars_.resize(n);
  seen_.resize(n);
  moved_.resize(n);
  extents_.resize(n);
  outside_.assign(n, {});
  for (std::size_t i = 0; i < n; ++i) {
    Car& c = cars_[i];
    c.options = &scenario_.overtaking.cars[i];
    c.rom = model_.make_state(i);
    c.rom.amplitudes = false;  // the study needs the loads only
    moved_[i].body = c.options->body;
    seen_[i].body = c.options->body;
    if (simulate) {
      std::unique_ptr<vehicle::VehicleSpec> own;
      if (!options_.specs) own = std::make_unique<vehicle::VehicleSpec>(vehicle::load_vehicle_spec(c.options->vehicle_file));
      const vehicle::VehicleSpec& spec = options_.specs ? options_.specs->get(c.options->vehicle_file) : *own;
      c.model = std::make_unique<vehicle::Vehicle>(spec, vehicle::vehicle_options(*c.options, ot.road, dt_));
      from_vehicle_state(c.model->state(), moved_[i], c.roll, c.pitch);
    } else {
      base::prescribed_motion(*c.options, ot.coupling, 0.0, moved_[i]);
    }
    if (ot.coupling == base::CouplingMode::one_way) base::prescribed_motion(*c.options, ot.coupling, 0.0, seen_[i]);
    else copy_kinematics(moved_[i], seen_[i]);
  }

  // Columns of the series (docs/runtime.md): time, then per car, then the pair/edge metrics.
  columns_ = {"time"};
  units_ = {"s"};
  static const std::array<const char*, 23> per_car = {"x",   "y",   "yaw",      "vx",  "vy",   "yaw_rate", "roll",   "pitch",
                                                      "lateral_displacement", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "C_D",
                                                      "C_S", "C_L", "C_Mx",     "C_My", "C_Mz", "wind_x", "wind_y"};
  static const std::array<const char*, 23> per_car_units = {"m", "m", "rad", "m/s", "m/s", "rad/s", "rad", "rad", "m", "N", "N", "N",
                                                            "N m", "N m", "N m", "-", "-", "-", "-", "-", "-", "m/s", "m/s"};
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = ot.cars[i].name;
    for (std::size_t k = 0; k < per_car.size(); ++k) {
      columns_.push_back(name + "." + per_car[k]);
      units_.emplace_back(per_car_units[k]);
    }
    for (std::size_t k = 0; k < base::kFeatureCount; ++k) {
      columns_.push_back(name + ".feature." + base::kFeatureColumns[k]);
      units_.emplace_back(base::kFeatureUnits[k]);
    }
  }
  for (const char* c : {"X_over_L", "clearance", "edge_clearance"}) columns_.emplace_back(c);
  for (const char* u : {"-", "m", "m"}) units_.emplace_back(u);
  if (options_.record_series) series_.assign(static_cast<std::size_t>(total_steps_) * columns_.size(), 0.0);

  min_clearance_.value = kInf;
  min_edge_.value = kInf;
}

RomStudy::~RomStudy() = default;

std::size_t RomStudy::car_count() const { return cars_.size(); }

const base::CarPlanarState& RomStudy::car_state(std::size_t car) const { return moved_.at(car); }
const base::AeroLoads& RomStudy::car_loads(std::size_t car) const { return cars_.at(car).loads; }
const vehicle::Vehicle* RomStudy::vehicle_model(std::size_t car) const { return cars_.at(car).model.get(); }

void RomStudy::step() {
  OVERTAKE_CHECK(!finished(), "RomStudy::step after the last step");
  const base::OvertakingOptions& ot = scenario_.overtaking;
  const double t1 = (static_cast<double>(step_) + 1.0) * dt_;
  // 1-2. Vehicles under the loads of step n; the poses the aerodynamics sees at t^{n+1}.
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    Car& c = cars_[i];
    if (c.model) {
      // The loads reach the vehicles through the full-order model's start-up ramp, so that both start alike.
      const double ramp = base::load_ramp(static_cast<double>(step_) * dt_);
      base::AeroLoads applied = c.loads;
      applied.force *= ramp;
      applied.moment *= ramp;
      c.model->set_aero_loads(applied);
      c.model->advance(dt_);
      // A diverged vehicle state (NaN) would crash outputs() (the kinematic tables index by the
      // wheel travel): stop the study with the car and the time instead.
      const std::array<double, vehicle::Vehicle::kStateSize> y = c.model->state();
      for (const double v : y)
        if (!std::isfinite(v))
          throw std::runtime_error("car '" + c.options->name + "': the vehicle model diverged at t = " + std::to_string(t1) +
                                   " s (the aerodynamic loads drove it beyond its range)");
      from_vehicle_state(y, moved_[i], c.roll, c.pitch);
    } else {
      base::prescribed_motion(*c.options, ot.coupling, t1, moved_[i]);
    }
    if (ot.coupling == base::CouplingMode::one_way) base::prescribed_motion(*c.options, ot.coupling, t1, seen_[i]);
    else copy_kinematics(moved_[i], seen_[i]);
  }
  // 3. Wind at each car, its features, the ROM's coefficients, the 3D loads for the next step.
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    Car& c = cars_[i];
    c.wind = wind_.velocity(seen_[i].x, seen_[i].y, t1);
    const base::CarFeatures f = base::car_features(seen_, i, c.wind, scenario_.air.density, L_);
    c.coefficients = model_.step(i, f, c.rom);
    c.loads = base::from_coefficients(c.coefficients, f.dynamic_pressure, c.options->body.frontal_area, c.options->body.wheelbase);
    c.features = base::to_feature_row(f);
    check_envelope(i, c.features);
  }
  // 4. Extremes and the series row.
  record(t1);
  ++step_;
}

void RomStudy::check_envelope(std::size_t car, const base::FeatureRow& row) {
  const rom::Envelope& env = model_.cars[car].envelope;
  bool outside = false;
  for (std::size_t k = 0; k < base::kFeatureCount; ++k) {
    const double margin = std::max(options_.envelope_tolerance * (env.max[k] - env.min[k]),
                                   options_.envelope_magnitude_margin * std::max(std::fabs(env.min[k]), std::fabs(env.max[k])));
    if (row[k] < env.min[k] - margin || row[k] > env.max[k] + margin) {
      ++outside_[car][k];
      outside = true;
    }
  }
  // Counted once per step however many cars and inputs leave it: the flag is reset by record().
  if (outside && !step_outside_) {
    step_outside_ = true;
    ++steps_any_outside_;
  }
}

void RomStudy::record(double t1) {
  step_outside_ = false;
  const std::size_t n = cars_.size();
  const base::RoadOptions& road = scenario_.overtaking.road;
  double pair_min = kInf, edge_min = kInf;
  for (std::size_t i = 0; i < n; ++i) extents_[i] = base::footprint_extent(moved_[i]);
  for (std::size_t i = 0; i < n; ++i) {
    const base::CarPlanarState& s = moved_[i];
    const double lateral = s.y - cars_[i].options->y;
    if (std::fabs(s.yaw) > peak_yaw_.value) peak_yaw_ = {std::fabs(s.yaw), t1, i, i};
    if (std::fabs(s.yaw_rate) > peak_rate_.value) peak_rate_ = {std::fabs(s.yaw_rate), t1, i, i};
    if (std::fabs(lateral) > peak_lateral_.value) peak_lateral_ = {std::fabs(lateral), t1, i, i};
    // The footprint's lowest corner is nearest the right edge, its highest the left one.
    const double right = extents_[i].lo_y - road.right_edge_y, left = road.left_edge_y() - extents_[i].hi_y;
    edge_min = std::min(edge_min, std::min(right, left));
    if (right < min_edge_.value) {
      min_edge_ = {right, t1, i, i};
      min_edge_right_ = true;
    }
    if (left < min_edge_.value) {
      min_edge_ = {left, t1, i, i};
      min_edge_right_ = false;
    }
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d = clearance(s, moved_[j], extents_[i], extents_[j]);
      pair_min = std::min(pair_min, d);
      if (d < min_clearance_.value) min_clearance_ = {d, t1, i, j};
      // Contact as the full-order model detects it (its first step; it ends the study there with
      // time.end_at_contact, as it ends a full-order run). A positive clearance means the bounding
      // boxes are apart, so the footprints are too: the separating-axis test only runs when not.
      if (std::isnan(contact_time_) && d <= 0.0 && base::footprints_overlap(s, moved_[j])) {
        contact_time_ = t1;
        contact_a_ = i;
        contact_b_ = j;
        ended_at_contact_ = scenario_.time.end_at_contact;
      }
    }
  }
  if (series_.empty()) return;
  double* row = series_.data() + static_cast<std::size_t>(step_) * columns_.size();
  *row++ = t1;
  for (std::size_t i = 0; i < n; ++i) {
    const Car& c = cars_[i];
    const base::CarPlanarState& s = moved_[i];
    const base::AeroCoefficients& k = c.coefficients;
    const double values[23] = {s.x,
                               s.y,
                               s.yaw,
                               s.vx,
                               s.vy,
                               s.yaw_rate,
                               c.roll,
                               c.pitch,
                               s.y - c.options->y,
                               c.loads.force.x(),
                               c.loads.force.y(),
                               c.loads.force.z(),
                               c.loads.moment.x(),
                               c.loads.moment.y(),
                               c.loads.moment.z(),
                               k.drag,
                               k.side,
                               k.lift,
                               k.roll,
                               k.pitch,
                               k.yaw,
                               c.wind.x(),
                               c.wind.y()};
    for (double v : values) *row++ = v;
    for (double v : c.features) *row++ = v;
  }
  *row++ = n > 1 ? base::x_over_L(moved_[0], moved_[1], L_) : 0.0;
  *row++ = pair_min;
  *row = edge_min;
}

void RomStudy::run() {
  while (!finished()) step();
}

StudySummary RomStudy::summary() const {
  StudySummary s;
  s.steps = step_;
  s.simulated_time = time();
  auto name = [&](std::size_t i) { return cars_[i].options->name; };
  s.peak_yaw = {peak_yaw_.value, peak_yaw_.time, name(peak_yaw_.a)};
  s.peak_yaw_rate = {peak_rate_.value, peak_rate_.time, name(peak_rate_.a)};
  s.peak_lateral_displacement = {peak_lateral_.value, peak_lateral_.time, name(peak_lateral_.a)};
  s.min_clearance = {min_clearance_.value, min_clearance_.time,
                     cars_.size() > 1 ? name(min_clearance_.a) + "-" + name(min_clearance_.b) : std::string()};
  s.min_edge_clearance = {min_edge_.value, min_edge_.time, name(min_edge_.a) + (min_edge_right_ ? " right edge" : " left edge")};
  s.contact_time = contact_time_;
  if (!std::isnan(contact_time_)) s.contact_cars = name(contact_a_) + " and " + name(contact_b_);
  s.ended_at_contact = ended_at_contact_;
  s.envelope.steps = step_;
  s.envelope.steps_any_outside = steps_any_outside_;
  s.envelope.steps_outside = outside_;
  for (const Car& c : cars_) s.envelope.cars.push_back(c.options->name);
  return s;
}

}  // namespace overtake::runtime
