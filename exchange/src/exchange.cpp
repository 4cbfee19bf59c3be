// One exchange step, t^n -> t^{n+1} = t^n + dt: the explicit, loosely coupled scheme of the
// reference study (aerodynamic loads of step n drive the vehicles over step n+1; the flow then
// sees the vehicles where they are at t^{n+1}):
//   1. Vehicles. Two-way and one-way: each vehicle model integrates dt under the loads of step n,
//      scaled by the start-up ramp base::load_ramp(t^n) (the full-order bodies appear impulsively
//      at t = 0); its state must stay finite. Uncoupled and forced: the car follows its
//      prescribed path (base::prescribed_motion: straight; forced adds sway and yaw).
//      -> moved: where each car is at t^{n+1}.
//   2. The poses the aerodynamics sees at t^{n+1}: moved, but in one-way mode the straight
//      prescribed paths (the flow does not see the motion it causes).  -> seen.
//   3. Per car, from the seen poses: the crosswind at its reference point
//      (base::CrosswindField, where gusts, zones and turbulence act) and its relative state
//      (base::car_features: X/L, gap, apparent wind ...).
//   4. The aerodynamic model: place the bodies at the seen poses, advance to t^{n+1}, read the
//      loads of every car (body axes at the reference point). They are held for step n+2.
//   5. The record of every car, and contact: the first step at which two footprints overlap.
// Steps 1 and 2 are move_cars and see_cars, step 5's contact is detect_contact.
#include "overtake/exchange/exchange.hpp"

#include <cmath>
#include <string>

#include "overtake/base/error.hpp"

namespace overtake::exchange {

namespace {

bool simulates_vehicles(base::CouplingMode mode) { return mode == base::CouplingMode::two_way || mode == base::CouplingMode::one_way; }

base::CarPose prescribed_pose(const base::CarPlanarState& planar) { return base::pose_of(planar, planar.body.reference_height); }

}  // namespace

Exchange::Exchange(const base::Scenario& scenario, std::span<const vehicle::VehicleSpec* const> specs)
    : coupling_(scenario.overtaking.coupling),
      wind_(scenario.overtaking.wind),
      dt_(scenario.time.step),
      density_(scenario.air.density),
      end_at_contact_(scenario.time.end_at_contact) {
  OVERTAKE_CHECK(scenario.kind == base::ScenarioKind::overtaking, "the exchange runs overtaking scenarios");
  const base::OvertakingOptions& ot = scenario.overtaking;
  OVERTAKE_CHECK(!ot.cars.empty(), "an overtaking scenario has cars");
  const std::size_t n = ot.cars.size();
  OVERTAKE_CHECK(!simulates_vehicles(coupling_) || specs.size() == n, "one vehicle spec per car");
  total_steps_ = std::lround(scenario.time.duration / dt_);
  L_ = ot.cars.front().body.length;
  cars_.resize(n);
  moved_.resize(n);
  seen_.resize(n);
  moved_pose_.resize(n);
  extents_.resize(n);
  inputs_.resize(n);
  records_.resize(n);
  held_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Car& c = cars_[i];
    c.options = &ot.cars[i];
    moved_[i].body = c.options->body;
    seen_[i].body = c.options->body;
    if (simulates_vehicles(coupling_)) {
      OVERTAKE_CHECK(specs[i] != nullptr, "a vehicle spec for every simulated car");
      c.vehicle = std::make_unique<vehicle::Vehicle>(*specs[i], vehicle::vehicle_options(*c.options, ot.road, dt_));
    }
  }
  move_cars(0.0, 0.0);
  see_cars(0.0);
}

Exchange::~Exchange() = default;

void Exchange::step(AeroModel& aero) {
  OVERTAKE_CHECK(!finished(), "Exchange::step after the last step");
  const double t0 = static_cast<double>(steps_) * dt_, t1 = static_cast<double>(steps_ + 1) * dt_;
  // 1-3.
  move_cars(t0, t1);
  see_cars(t1);
  // 4.
  aero.place(t1, inputs_);
  aero.advance(t1);
  // 5.
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    CarStep& r = records_[i];
    r.pose = moved_pose_[i];
    r.aero = aero.loads(i);
    r.features = base::to_feature_row(inputs_[i].features);
    r.wind = inputs_[i].wind;
    held_[i] = r.aero.loads;
  }
  ++steps_;
  detect_contact(t1);
}

// Steps 1 and 2 of the algorithm; at t1 = 0 (the constructor) the vehicles stay where their static
// equilibrium put them.
void Exchange::move_cars(double t0, double t1) {
  const double ramp = base::load_ramp(t0);
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    Car& c = cars_[i];
    if (c.vehicle) {
      if (t1 > t0) {
        base::AeroLoads applied = held_[i];
        applied.force *= ramp;
        applied.moment *= ramp;
        c.vehicle->set_aero_loads(applied);
        c.vehicle->advance(dt_);
        if (!c.vehicle->state_finite())
          throw VehicleDiverged("car '" + c.options->name + "': the vehicle model diverged at t = " + std::to_string(t1) +
                                " s (the aerodynamic loads drove it beyond its range)");
      }
      moved_pose_[i] = c.vehicle->pose();
      base::planar_of(moved_pose_[i], moved_[i]);
    } else {
      base::prescribed_motion(*c.options, coupling_, t1, moved_[i]);
      moved_pose_[i] = prescribed_pose(moved_[i]);
    }
    extents_[i] = base::footprint_extent(moved_[i]);
  }
}

// Steps 2 and 3: the seen poses, the wind at them and the relative state of every car.
void Exchange::see_cars(double t1) {
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    if (coupling_ == base::CouplingMode::one_way) {
      base::prescribed_motion(*cars_[i].options, coupling_, t1, seen_[i]);
      inputs_[i].pose = prescribed_pose(seen_[i]);
    } else {
      base::planar_of(moved_pose_[i], seen_[i]);  // the same numbers as moved_[i], its body left alone
      inputs_[i].pose = moved_pose_[i];
    }
  }
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    inputs_[i].wind = wind_.velocity(seen_[i].x, seen_[i].y, t1);
    inputs_[i].features = base::car_features(seen_, i, inputs_[i].wind, density_, L_);
  }
}

// Contact: footprints overlap only where their bounding boxes do, so the separating-axis test
// runs only then.
void Exchange::detect_contact(double t1) {
  if (contact_.happened()) return;
  for (std::size_t i = 0; i < cars_.size(); ++i)
    for (std::size_t j = i + 1; j < cars_.size(); ++j) {
      const base::FootprintExtent &a = extents_[i], &b = extents_[j];
      const bool boxes_overlap = a.lo_x <= b.hi_x && b.lo_x <= a.hi_x && a.lo_y <= b.hi_y && b.lo_y <= a.hi_y;
      if (boxes_overlap && base::footprints_overlap(moved_[i], moved_[j])) {
        contact_ = {t1, i, j};
        contact_step_ = steps_;
        return;
      }
    }
}

std::string Exchange::contact_cars() const {
  if (!contact_.happened()) return {};
  return cars_[contact_.first].options->name + " and " + cars_[contact_.second].options->name;
}

void Exchange::restore(long steps, std::span<const std::vector<double>> vehicles, std::span<const base::AeroLoads> held,
                       double contact_time, const std::string& contact_cars) {
  if (vehicles.size() != cars_.size() || held.size() != cars_.size())
    throw std::invalid_argument("holds " + std::to_string(vehicles.size()) + " cars, the scenario " + std::to_string(cars_.size()));
  if (steps < 0 || steps > total_steps_)
    throw std::invalid_argument("step " + std::to_string(steps) + " is outside the run's " + std::to_string(total_steps_) + " steps");
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    if (!cars_[i].vehicle) continue;
    try {
      cars_[i].vehicle->restore(vehicles[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("car '" + cars_[i].options->name + "': " + e.what());
    }
  }
  for (std::size_t i = 0; i < cars_.size(); ++i) held_[i] = held[i];
  steps_ = steps;
  contact_ = {};
  contact_step_ = -1;
  if (!std::isnan(contact_time)) {
    for (std::size_t i = 0; i < cars_.size() && !contact_.happened(); ++i)
      for (std::size_t j = i + 1; j < cars_.size(); ++j)
        if (cars_[i].options->name + " and " + cars_[j].options->name == contact_cars) {
          contact_ = {contact_time, i, j};
          contact_step_ = std::lround(contact_time / dt_);
          break;
        }
    if (!contact_.happened()) throw std::invalid_argument("contact between '" + contact_cars + "', cars the scenario does not have");
  }
  const double t = time();
  move_cars(t, t);
  see_cars(t);
}

}  // namespace overtake::exchange
