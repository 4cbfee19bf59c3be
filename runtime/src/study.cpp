#include "overtake/runtime/study.hpp"

#include "overtake/base/scenario_inputs.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"
#include "overtake/io/checkpoint_folder.hpp"
#include "overtake/vehicle_io/spec_io.hpp"

namespace overtake::runtime {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
  if (!slot) slot = std::make_unique<vehicle::VehicleSpec>(vehicle_io::load_vehicle_spec(vehicle_file));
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

// The ROM as the exchange's aerodynamic model: per car, the six coefficients from its relative
// state, and the loads from them over the apparent wind's dynamic pressure.
class RomStudy::RomAero final : public exchange::AeroModel {
 public:
  RomAero(const rom::Model& model, const base::OvertakingOptions& ot, int steps_per_exchange, bool amplitudes, bool correction) : model_(model) {
    for (std::size_t i = 0; i < ot.cars.size(); ++i) {
      state_.push_back(model_.make_state(i, steps_per_exchange));
      state_.back().amplitudes = amplitudes;  // off: the study needs the loads only
      state_.back().correction = correction;
      body_.push_back(&ot.cars[i].body);
    }
    out_.resize(ot.cars.size());
  }
  void place(double, std::span<const exchange::AeroInput> cars) override { cars_ = cars; }
  void advance(double) override {
    for (std::size_t i = 0; i < out_.size(); ++i) {
      const base::CarFeatures& f = cars_[i].features;
      out_[i].coefficients = model_.step(i, f, state_[i]);
      out_[i].loads = base::from_coefficients(out_[i].coefficients, f.dynamic_pressure, body_[i]->frontal_area, body_[i]->wheelbase);
    }
  }
  const exchange::AeroOutput& loads(std::size_t car) const override { return out_[car]; }
  const rom::RomState& state(std::size_t car) const { return state_[car]; }

 private:
  const rom::Model& model_;
  std::vector<rom::RomState> state_;
  std::vector<const base::BodyDimensions*> body_;
  std::vector<exchange::AeroOutput> out_;
  std::span<const exchange::AeroInput> cars_;
};

RomStudy::RomStudy(const base::Scenario& scenario, const rom::Model& model, const StudyOptions& options)
    : scenario_(scenario), model_(model), options_(options) {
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
  // The exchange step: the model's, or a whole multiple of it (the runtime's faster path: fewer
  // steps of the ROM and of the vehicle models, each vehicle sub-stepping at its max_step).
  const int steps_per_exchange = model_.steps_per_exchange(scenario_.time.step);
  if (steps_per_exchange == 0)
    throw base::InputError(file, "time.step",
                           std::to_string(scenario_.time.step) + " s, but the ROM was identified at " + std::to_string(model_.time_step) +
                               " s: set time.step to the model's step or a whole multiple of it");
  check_vehicles();

  std::vector<const vehicle::VehicleSpec*> specs;
  if (ot.coupling == base::CouplingMode::two_way || ot.coupling == base::CouplingMode::one_way)
    for (const base::CarOptions& c : ot.cars) {
      if (options_.specs) {
        specs.push_back(&options_.specs->get(c.vehicle_file));
      } else {
        own_specs_.push_back(std::make_unique<vehicle::VehicleSpec>(vehicle_io::load_vehicle_spec(c.vehicle_file)));
        specs.push_back(own_specs_.back().get());
      }
    }
  exchange_ = std::make_unique<exchange::Exchange>(scenario_, specs);
  exchange_->end_at_contact(scenario_.time.end_at_contact || options_.end_at_contact);
  aero_ = std::make_unique<RomAero>(model_, ot, steps_per_exchange, options_.field_amplitudes, options_.fidelity_correction);
  own_specs_.clear();  // the vehicle models keep their own copies
  training_.outside.assign(n, {});
  if (model_.corrected()) correction_.outside.assign(n, {});
  // Columns of the series (docs/runtime.md): time, then per car, then the pair/edge metrics.
  columns_ = {"time"};
  units_ = {"s"};
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = ot.cars[i].name;
    for (const SeriesColumn& c : kPerCarValueColumns) {
      columns_.push_back(name + "." + c.name);
      units_.emplace_back(c.unit);
    }
    for (std::size_t k = 0; k < base::kFeatureCount; ++k) {
      columns_.push_back(name + ".feature." + base::kFeatureColumns[k]);
      units_.emplace_back(base::kFeatureUnits[k]);
    }
  }
  for (const char* c : {"X_over_L", "clearance", "edge_clearance"}) columns_.emplace_back(c);
  for (const char* u : {"-", "m", "m"}) units_.emplace_back(u);
  if (options_.record_series) series_.assign(static_cast<std::size_t>(exchange_->total_steps()) * columns_.size(), 0.0);

  min_clearance_.value = kInf;
  min_edge_.value = kInf;
}

RomStudy::~RomStudy() = default;

std::size_t RomStudy::car_count() const { return exchange_->car_count(); }

const base::CarPlanarState& RomStudy::car_state(std::size_t car) const { return exchange_->moved(car); }
const base::AeroLoads& RomStudy::car_loads(std::size_t car) const { return exchange_->held_loads(car); }
const vehicle::Vehicle* RomStudy::vehicle_model(std::size_t car) const { return exchange_->vehicle_model(car); }

const rom::RomState& RomStudy::rom_state(std::size_t car) const { return aero_->state(car); }

void RomStudy::step() {
  OVERTAKE_CHECK(!finished(), "RomStudy::step after the last step");
  exchange_->step(*aero_);
  for (std::size_t i = 0; i < exchange_->car_count(); ++i) check_envelope(i, exchange_->record(i).features);
  record(exchange_->time());
}

void RomStudy::check_envelope(std::size_t car, const base::FeatureRow& row) {
  const auto tally = [&](const rom::Envelope& env, EnvelopeTally& t) {
    bool outside = false;
    for (std::size_t k = 0; k < base::kFeatureCount; ++k) {
      const double margin = std::max(options_.envelope_tolerance * (env.max[k] - env.min[k]),
                                     options_.envelope_magnitude_margin * std::max(std::fabs(env.min[k]), std::fabs(env.max[k])));
      if (row[k] < env.min[k] - margin || row[k] > env.max[k] + margin) {
        ++t.outside[car][k];
        outside = true;
      }
    }
    // Counted once per step however many cars and inputs leave it.
    if (outside && !t.step_outside) {
      t.step_outside = true;
      ++t.steps_any_outside;
    }
  };
  tally(model_.cars[car].envelope, training_);
  if (!correction_.outside.empty()) tally(model_.cars[car].correction.envelope, correction_);
}

void RomStudy::record(double t1) {
  training_.step_outside = correction_.step_outside = false;
  const exchange::Exchange& ex = *exchange_;
  const std::size_t n = ex.car_count();
  const base::RoadOptions& road = scenario_.overtaking.road;
  double pair_min = kInf, edge_min = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const base::CarPlanarState& s = ex.moved(i);
    const base::FootprintExtent& e = ex.extent(i);
    const double lateral = s.y - ex.car_options(i).y;
    if (std::fabs(s.yaw) > peak_yaw_.value) peak_yaw_ = {std::fabs(s.yaw), t1, i, i};
    if (std::fabs(s.yaw_rate) > peak_rate_.value) peak_rate_ = {std::fabs(s.yaw_rate), t1, i, i};
    if (std::fabs(lateral) > peak_lateral_.value) peak_lateral_ = {std::fabs(lateral), t1, i, i};
    // The footprint's lowest corner is nearest the right edge, its highest the left one.
    const double right = e.lo_y - road.right_edge_y, left = road.left_edge_y() - e.hi_y;
    edge_min = std::min(edge_min, std::min(right, left));
    if (right < min_edge_.value) {
      min_edge_ = {right, t1, i, i};
      min_edge_right_ = true;
    }
    if (left < min_edge_.value) {
      min_edge_ = {left, t1, i, i};
      min_edge_right_ = false;
    }
    if (std::isnan(left_road_time_) && std::min(right, left) < 0.0) {
      left_road_time_ = t1;
      left_road_car_ = i;
      left_road_right_ = right < left;
    }
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d = clearance(s, ex.moved(j), e, ex.extent(j));
      pair_min = std::min(pair_min, d);
      if (d < min_clearance_.value) min_clearance_ = {d, t1, i, j};
    }
  }
  if (series_.empty()) return;
  double* row = series_.data() + static_cast<std::size_t>(ex.steps_done() - 1) * columns_.size();
  *row++ = t1;
  for (std::size_t i = 0; i < n; ++i) {
    const exchange::CarStep& r = ex.record(i);
    const base::CarPlanarState& s = ex.moved(i);
    const base::AeroLoads& l = r.aero.loads;
    const base::AeroCoefficients& k = r.aero.coefficients;
    double* v = row;
    v[kX] = s.x;
    v[kY] = s.y;
    v[kYaw] = s.yaw;
    v[kVx] = s.vx;
    v[kVy] = s.vy;
    v[kYawRate] = s.yaw_rate;
    v[kRoll] = r.pose.roll;
    v[kPitch] = r.pose.pitch;
    v[kLateral] = s.y - ex.car_options(i).y;
    v[kFx] = l.force.x();
    v[kFy] = l.force.y();
    v[kFz] = l.force.z();
    v[kMx] = l.moment.x();
    v[kMy] = l.moment.y();
    v[kMz] = l.moment.z();
    v[kCD] = k.drag;
    v[kCS] = k.side;
    v[kCL] = k.lift;
    v[kCMx] = k.roll;
    v[kCMy] = k.pitch;
    v[kCMz] = k.yaw;
    v[kWindX] = r.wind.x();
    v[kWindY] = r.wind.y();
    row += kPerCarValues;
    for (const double f : r.features) *row++ = f;
  }
  *row++ = n > 1 ? base::x_over_L(ex.moved(0), ex.moved(1), ex.reference_length()) : 0.0;
  *row++ = pair_min;
  *row = edge_min;
}

void RomStudy::run() {
  while (!finished()) step();
}

// A ROM knows the body it was trained for only by its coefficients' reference area and length: a
// car of another frontal area or wheelbase (another vehicle) would get the trained body's loads.
void RomStudy::check_vehicles() {
  for (std::size_t i = 0; i < scenario_.overtaking.cars.size(); ++i) {
    const base::CarOptions& c = scenario_.overtaking.cars[i];
    const rom::CarModel& m = model_.cars[i];
    std::string differs;
    auto compare = [&](const char* what, double car, double trained, const char* unit) {
      if (std::fabs(car - trained) <= 0.01 * std::fabs(trained)) return;
      char text[160];
      std::snprintf(text, sizeof text, "%s%s %.4g %s (the model's %.4g %s)", differs.empty() ? "" : ", ", what, car, unit, trained, unit);
      differs += text;
    };
    compare("frontal area", c.body.frontal_area, m.frontal_area, "m^2");
    compare("wheelbase", c.body.wheelbase, m.wheelbase, "m");
    if (m.length > 0.0) {  // recorded by models of schema version 3
      compare("length", c.body.length, m.length, "m");
      compare("width", c.body.width, m.width, "m");
      compare("height", c.body.height, m.height, "m");
    }
    if (!m.outline_fnv1a64.empty() && !c.body.outline_file.empty()) {
      const std::string found = base::file_fingerprint(c.body.outline_file);
      if (found != m.outline_fnv1a64)
        differs += std::string(differs.empty() ? "" : ", ") + "plan-view outline " + c.body.outline_file.filename().string() +
                   " (fnv1a64 " + found + ", the model's " + m.outline_fnv1a64 + ")";
    }
    if (!m.surface_fnv1a64.empty() && !c.body.surface_file.empty()) {
      const std::string found = base::file_fingerprint(c.body.surface_file);
      if (found != m.surface_fnv1a64)
        differs += std::string(differs.empty() ? "" : ", ") + "surface " + c.body.surface_file.filename().string() + " (fnv1a64 " + found +
                   ", the model's " + m.surface_fnv1a64 + ")";
    }
    if (differs.empty()) continue;
    if (!options_.allow_other_vehicle)
      throw base::InputError(c.vehicle_file.string(), "body",
                             "car '" + c.name + "' is not the vehicle the ROM's car slot " + std::to_string(i) + " ('" + m.name +
                                 "') was trained for: " + differs +
                                 "; train a model on this vehicle's full-order runs, or run it anyway with --allow-other-vehicle "
                                 "(the loads are then the trained vehicle's, scaled by its area)");
    other_vehicles_.push_back(c.name + ": " + differs);
  }
}

base::CarSeries RomStudy::car_series(std::size_t car) const {
  OVERTAKE_CHECK(has_series(), "RomStudy::car_series needs a study that recorded its series");
  base::CarSeries c;
  c.car = exchange_->car_options(car).name;
  const std::size_t at = car_column(car), xl = car_column(0) + kPerCarValues + base::kXOverL;
  for (long n = 0; n < steps_done(); ++n) {
    const double* row = series_row(n);
    const double* v = row + at;
    c.t.push_back(row[0]);
    c.xl.push_back(row[xl]);
    c.drag.push_back(-v[kFx]);
    c.side.push_back(v[kFy]);
    c.lift.push_back(v[kFz]);
    c.roll_moment.push_back(v[kMx]);
    c.pitch_moment.push_back(v[kMy]);
    c.yaw_moment.push_back(v[kMz]);
    c.yaw.push_back(v[kYaw]);
    c.lateral.push_back(v[kLateral]);
  }
  return c;
}

StudySummary RomStudy::summary() const {
  const exchange::Exchange& ex = *exchange_;
  StudySummary s;
  s.steps = ex.steps_done();
  s.simulated_time = time();
  auto name = [&](std::size_t i) { return ex.car_options(i).name; };
  s.peak_yaw = {peak_yaw_.value, peak_yaw_.time, name(peak_yaw_.a)};
  s.peak_yaw_rate = {peak_rate_.value, peak_rate_.time, name(peak_rate_.a)};
  s.peak_lateral_displacement = {peak_lateral_.value, peak_lateral_.time, name(peak_lateral_.a)};
  s.min_clearance = {min_clearance_.value, min_clearance_.time, ex.car_count() > 1 ? name(min_clearance_.a) + "-" + name(min_clearance_.b) : std::string()};
  s.min_edge_clearance = {min_edge_.value, min_edge_.time, name(min_edge_.a) + (min_edge_right_ ? " right edge" : " left edge")};
  s.contact_time = ex.contact().time;
  s.contact_cars = ex.contact_cars();
  s.ended_at_contact = ex.contact().happened() && ex.ends_at_contact();
  s.left_road_time = left_road_time_;
  s.other_vehicles = other_vehicles_;
  if (!std::isnan(left_road_time_)) s.left_road = name(left_road_car_) + (left_road_right_ ? " right edge" : " left edge");
  s.envelope.steps = ex.steps_done();
  s.envelope.steps_any_outside = training_.steps_any_outside;
  s.envelope.steps_outside = training_.outside;
  for (std::size_t i = 0; i < ex.car_count(); ++i) s.envelope.cars.push_back(name(i));
  if (!correction_.outside.empty()) {
    s.correction_envelope.steps = ex.steps_done();
    s.correction_envelope.steps_any_outside = correction_.steps_any_outside;
    s.correction_envelope.steps_outside = correction_.outside;
    s.correction_envelope.cars = s.envelope.cars;
  }
  if (ex.car_count() >= 2) {
    s.coverage = rom::coverage(model_, base::scenario_inputs(scenario_));
    if (s.coverage.available) s.coverage_nearest = model_.sources[s.coverage.nearest].scenario;
  }
  return s;
}

}  // namespace overtake::runtime
