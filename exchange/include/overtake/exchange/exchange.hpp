// The car exchange of an overtaking study: the vehicle models and the aerodynamic model (any
// AeroModel) trade loads and motion once per exchange step dt, as in the reference study (Fluent
// and the multibody model every 1 ms). The full-order driver (fullorder/coupled) and the ROM
// runtime (runtime/) both run their studies through this one loop; the algorithm is at the top
// of exchange/src/exchange.cpp.
//
// What it owns: the cars' state (where a car is, `moved`, and where the aerodynamics sees it,
// `seen`: they differ in one-way mode only), the coupling modes, the start-up load ramp, the
// checks on the vehicle state, contact detection and the per-step record of every car.
// What it does not: files, plots, progress, checkpoints on disk (the drivers do those from the
// record and from the accessors below).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "overtake/base/conventions.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/base/scenario.hpp"
#include "overtake/base/wind.hpp"
#include "overtake/exchange/aero_model.hpp"
#include "overtake/vehicle/spec.hpp"
#include "overtake/vehicle/vehicle.hpp"

namespace overtake::exchange {

/// A vehicle model's state stopped being finite: the loads drove it beyond its range.
class VehicleDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One car's record of one exchange step, at t^{n+1}.
struct CarStep {
  /// Where the car is (its motion: in one-way mode not the pose the aerodynamics saw). On a
  /// prescribed path: level, the reference point at its design height.
  base::CarPose pose;
  AeroOutput aero;                                 ///< the aerodynamic model's loads at t^{n+1}
  base::FeatureRow features{};                     ///< the relative state the aerodynamics saw
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();  ///< crosswind at the seen reference point, ground frame [m/s]
};

/// The first step at which two cars' footprints overlap (base::footprints_overlap).
struct Contact {
  double time = std::numeric_limits<double>::quiet_NaN();  ///< [s]; NaN: none yet
  std::size_t first = 0, second = 0;                       ///< the cars, first < second
  bool happened() const { return !std::isnan(time); }
};

class Exchange {
 public:
  /// `scenario` must be an overtaking scenario and outlive the exchange. `specs[i]` is car i's
  /// vehicle spec; used (and required) only where the vehicles are simulated (two-way, one-way).
  /// Builds the vehicle models, settled to static equilibrium, and the cars' poses at t = 0.
  Exchange(const base::Scenario& scenario, std::span<const vehicle::VehicleSpec* const> specs);
  ~Exchange();
  Exchange(const Exchange&) = delete;
  Exchange& operator=(const Exchange&) = delete;

  /// One exchange step, t^n -> t^{n+1} (allocates nothing). Precondition: !finished(). Throws
  /// VehicleDiverged, or the aerodynamic model's AeroDiverged; the step is then not counted.
  void step(AeroModel& aero);
  /// After the last step, or after the contact step when the study ends at contact.
  bool finished() const { return (contact_.happened() && end_at_contact_) || steps_ >= total_steps_; }
  /// Whether the study ends at the first contact: the scenario's time.end_at_contact unless set here.
  void end_at_contact(bool end) { end_at_contact_ = end; }
  bool ends_at_contact() const { return end_at_contact_; }

  long steps_done() const { return steps_; }
  long total_steps() const { return total_steps_; }
  double time_step() const { return dt_; }
  double time() const { return static_cast<double>(steps_) * dt_; }
  std::size_t car_count() const { return cars_.size(); }
  /// Length that X/L is measured in: cars[0]'s body length [m].
  double reference_length() const { return L_; }
  const base::CarOptions& car_options(std::size_t car) const { return *cars_[car].options; }

  /// Where car `car` is, ground frame (the last step's, or t = 0 before the first).
  const base::CarPlanarState& moved(std::size_t car) const { return moved_[car]; }
  /// Where the aerodynamics sees it (equal to moved() but in one-way mode).
  const base::CarPlanarState& seen(std::size_t car) const { return seen_[car]; }
  std::span<const base::CarPlanarState> moved() const { return moved_; }
  std::span<const base::CarPlanarState> seen() const { return seen_; }
  /// What the aerodynamic model was (or, before the first step, will first be) given.
  std::span<const AeroInput> aero_inputs() const { return inputs_; }
  /// The bounding box of car `car`'s footprint at moved() [m].
  const base::FootprintExtent& extent(std::size_t car) const { return extents_[car]; }
  /// The record of the last step (valid after the first).
  const CarStep& record(std::size_t car) const { return records_[car]; }
  /// The loads the vehicles get in the next step (before the ramp).
  const base::AeroLoads& held_loads(std::size_t car) const { return held_[car]; }
  /// The vehicle model of a car; null on a prescribed path (uncoupled, forced).
  const vehicle::Vehicle* vehicle_model(std::size_t car) const { return cars_[car].vehicle.get(); }

  const Contact& contact() const { return contact_; }
  /// True when the last step was the contact step.
  bool contact_in_last_step() const { return contact_.happened() && contact_step_ == steps_; }
  /// "car1 and car2"; empty without contact.
  std::string contact_cars() const;

  /// Back to the end of step `steps` of an earlier run of the same scenario: the vehicles from
  /// their checkpoint() (empty for a car on a prescribed path), the loads they hold, and the
  /// contact so far (time NaN: none; cars as contact_cars() wrote them). Throws
  /// std::invalid_argument when a part does not fit this exchange.
  void restore(long steps, std::span<const std::vector<double>> vehicles, std::span<const base::AeroLoads> held,
               double contact_time, const std::string& contact_cars);

 private:
  struct Car {
    const base::CarOptions* options = nullptr;
    std::unique_ptr<vehicle::Vehicle> vehicle;  // absent on a prescribed path
  };
  void move_cars(double t0, double t1);
  void see_cars(double t1);
  void detect_contact(double t1);

  base::CouplingMode coupling_;
  base::CrosswindField wind_;
  double dt_ = 0.0;
  double L_ = 5.0;
  double density_ = 1.204;
  long total_steps_ = 0;
  long steps_ = 0;
  bool end_at_contact_ = false;
  std::vector<Car> cars_;
  std::vector<base::CarPlanarState> moved_, seen_;
  std::vector<base::CarPose> moved_pose_;
  std::vector<base::FootprintExtent> extents_;
  std::vector<AeroInput> inputs_;
  std::vector<CarStep> records_;
  std::vector<base::AeroLoads> held_;
  Contact contact_;
  long contact_step_ = -1;
};

}  // namespace overtake::exchange
