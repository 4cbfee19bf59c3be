// One what-if study on the ROM: an overtaking scenario, a loaded rom::Model, one vehicle model per
// car. The exchange (exchange/exchange.hpp) runs the study's steps, the same loop as the
// full-order model's, with the ROM as its aerodynamic model (RomAero, in study.cpp): per car and
// step, the ROM's six coefficients from the car's relative state (rom::Model::step) and from them
// the 3D loads in body axes at the reference point (base::from_coefficients,
// docs/conventions.md). This class adds what a study reports: the training-envelope check of
// every input, the running extremes and the time series.
// step() allocates nothing: every buffer is sized by the constructor.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "overtake/base/car_series.hpp"
#include "overtake/base/conventions.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/base/scenario.hpp"
#include "overtake/exchange/exchange.hpp"
#include "overtake/rom/coverage.hpp"
#include "overtake/rom/model.hpp"
#include "overtake/vehicle/spec.hpp"
#include "overtake/vehicle/vehicle.hpp"

namespace overtake::runtime {

/// The values of one car in a row of a study's series, in order (their names and units:
/// kPerCarValueColumns). Ground frame for positions and velocities, body axes at the reference
/// point for the loads (docs/conventions.md).
enum PerCarValue : std::size_t {
  kX, kY, kYaw, kVx, kVy, kYawRate, kRoll, kPitch, kLateral,
  kFx, kFy, kFz, kMx, kMy, kMz,
  kCD, kCS, kCL, kCMx, kCMy, kCMz,
  kWindX, kWindY,
  kPerCarValues
};
struct SeriesColumn {
  const char* name;
  const char* unit;
};
inline constexpr std::array<SeriesColumn, kPerCarValues> kPerCarValueColumns = {{
    {"x", "m"}, {"y", "m"}, {"yaw", "rad"}, {"vx", "m/s"}, {"vy", "m/s"}, {"yaw_rate", "rad/s"}, {"roll", "rad"}, {"pitch", "rad"},
    {"lateral_displacement", "m"},
    {"Fx", "N"}, {"Fy", "N"}, {"Fz", "N"}, {"Mx", "N m"}, {"My", "N m"}, {"Mz", "N m"},
    {"C_D", "-"}, {"C_S", "-"}, {"C_L", "-"}, {"C_Mx", "-"}, {"C_My", "-"}, {"C_Mz", "-"},
    {"wind_x", "m/s"}, {"wind_y", "m/s"},
}};

/// Vehicle specs read once and shared by the runs of a sweep (thread-safe).
class SpecCache {
 public:
  const vehicle::VehicleSpec& get(const std::filesystem::path& vehicle_file);

 private:
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<vehicle::VehicleSpec>> specs_;
};

struct StudyOptions {
  /// An input counts as outside the training envelope when it leaves
  /// [min - tolerance (max - min), max + tolerance (max - min)] [-].
  double envelope_tolerance = 0.0;
  /// ... or by more than this fraction of the larger trained magnitude, max(|min|, |max|) [-]:
  /// an input that was constant in training (the speed difference of a campaign at fixed speeds)
  /// is not flagged for the few mm/s the speed-holding drive lets it drift.
  double envelope_magnitude_margin = 0.01;
  /// Keep the time series (run); a sweep needs the metrics only.
  bool record_series = true;
  /// End the study at the first contact of two cars even when the scenario's time.end_at_contact
  /// does not ask for it: the model has no contact either, and past it the loads are not
  /// aerodynamics. False: the scenario decides (verify, which compares with the full order's run).
  bool end_at_contact = true;
  /// Run a car whose body differs from the one its model car slot was trained for (frontal area or
  /// wheelbase more than 1 % apart); the study says so in every output. False: refused.
  bool allow_other_vehicle = false;
  /// Specs shared between studies; null: each study reads its own.
  SpecCache* specs = nullptr;
  /// Evaluate the POD amplitude maps every step, for a flow-field reconstruction (the live page):
  /// rom_state(car).field_amplitudes then holds the step's amplitudes. They cost about 70 % of a
  /// step, so a study that needs the loads alone leaves this off.
  bool field_amplitudes = false;
  /// Apply the model's fidelity correction (a model trained on 2D runs with a 3D correction); false:
  /// its base fidelity's answer, the 2D-only ROM that verify scores beside it. No effect on a model
  /// of one fidelity.
  bool fidelity_correction = true;
};

/// Steps on which each input of each car lay outside the model's training envelope.
struct EnvelopeReport {
  std::vector<std::string> cars;
  std::vector<std::array<long, base::kFeatureCount>> steps_outside;  ///< [car][feature]
  long steps_any_outside = 0;  ///< steps with at least one input of one car outside
  long steps = 0;
  bool left() const { return steps_any_outside > 0; }
  /// One line per car that left it, e.g. "car2: x_over_L on 120 of 4000 steps, ..."; empty when inside.
  std::vector<std::string> describe() const;
};

/// An extreme of the run: its value, when, and on which car.
struct Extremum {
  double value = 0.0;
  double time = 0.0;  ///< [s]
  std::string car;    ///< car name, or "car1-car2" for a pair, or the edge ("car1 right edge")
};

struct StudySummary {
  long steps = 0;
  double simulated_time = 0.0;  ///< [s]
  Extremum peak_yaw;                   ///< max |yaw| [rad]
  Extremum peak_yaw_rate;              ///< max |yaw rate| [rad/s]
  Extremum peak_lateral_displacement;  ///< max |y - y0| [m]
  /// Min distance between two cars' footprints [m]: their lateral gap while they are alongside
  /// (x-extents overlap; negative means the footprints overlap in y there), the distance between
  /// their ground-frame bounding boxes otherwise. +inf with one car.
  Extremum min_clearance;
  Extremum min_edge_clearance;         ///< min distance of a footprint corner inside a road edge [m]
  /// The first step at which two cars' footprints overlap (base::footprints_overlap, the full-order
  /// model's test): its time [s] (NaN: none) and the cars ("car1 and car2"). The model has no
  /// contact either: past it the loads are not aerodynamics.
  double contact_time = std::numeric_limits<double>::quiet_NaN();
  std::string contact_cars;
  bool ended_at_contact = false;  ///< the study ended at contact_time (StudyOptions::end_at_contact, time.end_at_contact)
  /// The first step at which a car's footprint crosses a road edge: its time [s] (NaN: none),
  /// the car and the edge ("car2 left edge").
  double left_road_time = std::numeric_limits<double>::quiet_NaN();
  std::string left_road;
  /// With StudyOptions::allow_other_vehicle: one line per car whose body differs from its model
  /// car slot's ("car2: frontal area 4.5 m^2, the model's 2.334 m^2"); empty when none does.
  std::vector<std::string> other_vehicles;
  EnvelopeReport envelope;
  /// With a model corrected to another fidelity: the steps outside the envelope of the runs its
  /// correction was fitted on (its answer there is the base's with an extrapolated correction);
  /// no cars otherwise.
  EnvelopeReport correction_envelope;
  /// Where the scenario lies against the model's training runs (rom/coverage.hpp); not available
  /// for a model that does not record its runs' inputs, or a study of one car.
  rom::Coverage coverage;
  std::string coverage_nearest;  ///< the nearest training run's scenario name
};

class RomStudy {
 public:
  /// Throws base::InputError when the scenario does not fit the model: not an overtaking
  /// scenario, more cars than the model has car slots, a partner the model never saw, a time
  /// step other than the one the model was identified at, or (unless
  /// options.allow_other_vehicle) a car whose body differs from its car slot's.
  RomStudy(const base::Scenario& scenario, const rom::Model& model, const StudyOptions& options = {});
  ~RomStudy();
  RomStudy(const RomStudy&) = delete;
  RomStudy& operator=(const RomStudy&) = delete;

  /// One exchange step (allocates nothing). Precondition: !finished().
  void step();
  /// All remaining steps.
  void run();
  /// After the last step, or at the step the cars touched when the scenario has time.end_at_contact.
  bool finished() const { return exchange_->finished(); }
  long steps_done() const { return exchange_->steps_done(); }
  long total_steps() const { return exchange_->total_steps(); }
  double time_step() const { return exchange_->time_step(); }
  double time() const { return exchange_->time(); }

  StudySummary summary() const;
  const base::Scenario& scenario() const { return scenario_; }
  std::size_t car_count() const;
  /// Current state of a car (its motion, not the pose the aerodynamics sees in one-way).
  const base::CarPlanarState& car_state(std::size_t car) const;
  const base::AeroLoads& car_loads(std::size_t car) const;
  /// The vehicle model of a car; null when its motion is prescribed (uncoupled, forced).
  const vehicle::Vehicle* vehicle_model(std::size_t car) const;
  /// The car's ROM state after the last step (its field amplitudes with options.field_amplitudes).
  const rom::RomState& rom_state(std::size_t car) const;

  /// The time series: row-major [steps_done, columns]; empty unless options.record_series.
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::string>& units() const { return units_; }
  const double* series_row(long step) const { return series_.data() + static_cast<std::size_t>(step) * columns_.size(); }
  bool has_series() const { return !series_.empty(); }
  /// The columns of one car in a row: its PerCarValue values, then its kFeatureCount features.
  static constexpr std::size_t kPerCarColumns = kPerCarValues + base::kFeatureCount;
  /// Column of the first per-car column of `car` (docs/runtime.md, "Time series").
  std::size_t car_column(std::size_t car) const { return 1 + car * kPerCarColumns; }
  /// Car `car`'s series (t, X/L of cars[0]'s features, the six loads, yaw, lateral displacement)
  /// over the steps done; needs options.record_series.
  base::CarSeries car_series(std::size_t car) const;

 private:
  class RomAero;
  void check_vehicles();
  void check_envelope(std::size_t car, const base::FeatureRow& row);
  void record(double t1);

  base::Scenario scenario_;
  const rom::Model& model_;
  StudyOptions options_;
  std::vector<std::unique_ptr<vehicle::VehicleSpec>> own_specs_;  // when options.specs is null
  std::unique_ptr<exchange::Exchange> exchange_;
  std::unique_ptr<RomAero> aero_;
  std::vector<std::string> columns_, units_;
  std::vector<double> series_;
  // Envelope and extremes, indexed by car (pairs: i * n + j).
  // One envelope's tally: steps outside it per car and feature, and steps with any input outside.
  struct EnvelopeTally {
    std::vector<std::array<long, base::kFeatureCount>> outside;
    long steps_any_outside = 0;
    bool step_outside = false;  // this step already counted (reset by record())
  };
  EnvelopeTally training_, correction_;
  struct Running {
    double value = 0.0, time = 0.0;
    std::size_t a = 0, b = 0;
  };
  Running peak_yaw_, peak_rate_, peak_lateral_, min_clearance_, min_edge_;
  bool min_edge_right_ = true;
  std::vector<std::string> other_vehicles_;
  double left_road_time_ = std::numeric_limits<double>::quiet_NaN();
  std::size_t left_road_car_ = 0;
  bool left_road_right_ = true;
};

}  // namespace overtake::runtime
