// `overtake verify`: a ROM run scored against a full-order run of the same scenario.
//
// 1. Histories. The ROM runs the scenario on the runtime (runtime::RomStudy); the full-order run
//    is read from its snapshot dataset (or rerun on the grid the ROM was trained on). A dataset
//    whose scenario or grid differs from the one verified is refused. Both give, per car and per
//    exchange step: drag D = -Fx, side force Fy, yaw moment Mz (body axes, at the centre of the
//    four hubs, docs/conventions.md), yaw angle, lateral displacement y - y0, and the pair's X/L
//    (car 2 relative to car 1) and lateral gap.
// 2. Quasi-steady baseline: each car alone at its apparent-wind yaw angle beta(t) and dynamic
//    pressure q(t) along the full-order run, from the car's single-car curves of that grid
//    (base/calibration.hpp): D = q A C_D(beta), Fy = q A C_S(beta), Mz = q A l C_Mz(beta). A
//    plan-view run takes the calibrated 2D curve of its grid (l the wheelbase); a 3D run the car
//    alone in 3D on the 3D preset of the same name (`curves_3d`, l its moment length).
// 3. Scores (per car, ROM and baseline alike, forces after a zero-phase 3 Hz low-pass: a
//    2nd-order Butterworth run forward and backward):
//    - RMS error over -2 <= X/L <= 2 divided by the full-order peak-to-peak there;
//    - the peak (the full-order extremum farthest from its window mean, and the other's extremum of
//      the same sign): value error over the peak-to-peak, position error in X/L, and the phase lag
//      in seconds (position error x L / closing speed);
//    - motion (ROM only): peak |yaw angle| and peak |lateral displacement| relative to the
//      full-order peaks, and the minimum lateral gap error [m].
// 4. Verdict: every score within its threshold (Thresholds, defaults from the issue) -> pass.
#pragma once

#include <cmath>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "overtake/base/car_series.hpp"
#include "overtake/base/scenario.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/runtime/study.hpp"

namespace overtake::verify {

/// Pass limits (fractions of the full-order peak-to-peak or peak, X/L, m).
struct Thresholds {
  double side_force = 0.10;      ///< RMS error of Fy / p2p
  double yaw_moment = 0.10;      ///< RMS error of Mz / p2p
  double drag = 0.15;            ///< RMS error of D / p2p
  double peak_position = 0.10;   ///< |X/L error| of each force peak
  double peak_yaw = 0.10;        ///< relative error of the peak |yaw angle|
  double peak_lateral = 0.10;    ///< relative error of the peak |lateral displacement|
  double baseline_ratio = 2.0;   ///< the ROM's force errors at least this many times below the baseline's (reported)
  double coupling_effect = 0.25; ///< |ROM / full-order size of (two-way - uncoupled) - 1|, same sign required
  /// RMS errors of lift, roll and pitch moment / p2p, held to them where VerifyOptions::all_six_loads.
  double lift = 0.15, roll_moment = 0.15, pitch_moment = 0.15;
};

struct VerifyOptions {
  double lowpass_hz = 3.0;
  double window_min = -2.0, window_max = 2.0;  ///< X/L window of the scores
  Thresholds thresholds;
  /// The fidelity of the full order verified against ("plan-view-2d", "3d"); empty: the model's.
  std::string fidelity;
  /// Compare with a full order of another fidelity than `fidelity` (else such a dataset is refused).
  bool across_fidelities = false;
  /// Hold lift, roll and pitch moment to their thresholds too: set for a 3D full order, whose six
  /// loads all come from the flow (the plan view's lift and moments about x and y come from its
  /// calibration, and are scored but not held).
  bool all_six_loads = false;
};

/// One car's histories, one row per exchange step.
struct History {
  std::vector<base::CarSeries> cars;  ///< per car, in the scenario's order
  std::vector<double> gap;  ///< lateral gap between cars 1 and 2 [m] (empty with one car)
  double closing_speed = 0.0;  ///< |v2 - v1| [m/s]
  double wall_seconds = 0.0;
};

/// Scores of one force channel.
struct ForceScore {
  double rms = 0.0;            ///< RMS error / full-order peak-to-peak
  double peak_value = 0.0;     ///< (other - full order) at the peaks / peak-to-peak
  double peak_position = 0.0;  ///< other - full order [X/L]; a peak's position is the middle of the stretch within 1 % of the peak-to-peak of its extreme
  double phase_lag = 0.0;      ///< peak_position x L / closing speed [s]; > 0: the other peaks later
  double fom_peak_xl = 0.0, other_peak_xl = 0.0;
  /// The full-order extreme reaches the window's edge (a load still rising or levelling off there):
  /// it is not a peak of the window, and its position is reported but not held to the threshold.
  bool fom_peak_at_edge = false;
};
struct CarScore {
  std::string name;
  ForceScore drag, side, yaw_moment;  ///< the ROM's
  ForceScore lift, roll_moment, pitch_moment;  ///< the ROM's, of the other three loads
  ForceScore qs_drag, qs_side, qs_yaw_moment;  ///< the quasi-steady baseline's
  double peak_yaw_error = 0.0;      ///< relative
  double peak_lateral_error = 0.0;  ///< relative
  double fom_peak_yaw_deg = 0.0, rom_peak_yaw_deg = 0.0;
  double fom_peak_lateral = 0.0, rom_peak_lateral = 0.0;  ///< [m]
  /// With a full-order replica (score_replica): the replica scored against the full-order run
  /// like the ROM, the full-order model's own reproducibility.
  ForceScore replica_drag, replica_side, replica_yaw_moment;
  /// With an ensemble of full-order runs (score_ensemble): the ROM against its first member alone
  /// (the score of a single run), and each member against the mean of the others (rms: the root
  /// mean square over the members; peak_position: the mean of |.|): the scatter of single runs.
  ForceScore single_drag, single_side, single_yaw_moment;
  ForceScore member_drag, member_side, member_yaw_moment;
};
/// The coupling effect of one force channel: delta = (two-way - uncoupled), low-passed, over the
/// window; the ROM's delta against the full order's.
struct CouplingEffect {
  double fom_rms = 0.0, rom_rms = 0.0;  ///< RMS of each delta over the window [N or N m]
  double size_ratio = 0.0;              ///< rom_rms / fom_rms
  double correlation = 0.0;             ///< of the two deltas over the window (> 0: same sign)
  bool within(double tolerance) const { return correlation > 0.0 && std::fabs(size_ratio - 1.0) <= tolerance; }
};
/// The flow field rebuilt from the model's POD modes (mean + modes a, a the ROM's amplitudes at
/// that step) against a full-order snapshot of the same scenario.
struct FieldError {
  std::string car;
  double x_over_L = 0.0;  ///< car 2 relative to car 1 at the snapshot
  long step = 0;          ///< the snapshot's exchange step
  /// RMS of the velocity error |u_rom - u_fom| over the box's fluid cells (both fields' masks),
  /// relative to the RMS of the full order's |u| there [-].
  double rom = 0.0;
  /// The same for the modes' mean field alone: what the modes and amplitudes add beyond it.
  double mean_only = 0.0;
};

struct VerifyResult {
  std::string scenario;
  std::vector<CarScore> cars;
  double min_gap_fom = 0.0, min_gap_rom = 0.0;  ///< [m]
  bool inside_envelope = true;
  std::vector<std::string> envelope_notes;
  /// Where the comparison was cut short (a scenario with time.end_at_contact whose cars touched:
  /// each model ends at its own step of contact, and the two are compared over the steps both ran).
  std::vector<std::string> notes;
  double wall_ratio = 0.0;                      ///< full-order wall time / ROM wall time
  double fom_wall_seconds = 0.0, rom_wall_seconds = 0.0;
  bool baseline_available = false;
  /// With an uncoupled full-order run: per car, drag / side force / yaw moment coupling effects.
  std::vector<std::array<CouplingEffect, 3>> coupling;
  /// With a full-order replica: its file and how its scenario differs from the verified one.
  bool replica_available = false;
  std::string replica_file, replica_difference;
  /// Full-order runs scored against: 1, or the members of an ensemble (their mean is the full order).
  int ensemble_size = 1;
  std::vector<std::string> failures;            ///< one line per score beyond its threshold
  /// The flow field rebuilt from the model's POD modes against the full order's snapshots at
  /// X/L = -2, 0 and +1, per car (empty: the model has no modes file or the run no snapshots of
  /// the modes' box). Reported, not a pass criterion.
  std::vector<FieldError> field;
  /// The fidelity of the full-order runs scored against.
  std::string fidelity;
  /// With a model corrected from its base fidelity (rom::FidelityCorrection): the same model without
  /// its correction scored the same way (its base fidelity's answer, e.g. the 2D-only ROM beside the
  /// 3D-corrected one). Informational; empty otherwise.
  std::vector<CarScore> uncorrected;
  bool passed() const { return failures.empty(); }
};

/// Histories from a full-order dataset; `scenario` sets the initial lateral positions.
History fom_history(const io::SnapshotReader& dataset, const base::Scenario& scenario);

/// Histories of a finished ROM study (its series must be recorded).
History rom_history(const runtime::RomStudy& study);

/// Refuses (InputError naming the dataset) one whose scenario or grid is not `scenario`'s: the
/// effective configurations are compared without their `output` sections.
void check_same_scenario(const io::SnapshotReader& dataset, const base::Scenario& scenario);
/// How the dataset's scenario differs from `scenario` ("" when it does not): the first differing
/// line of the two configurations without their `output` sections, or the grid.
std::string scenario_difference(const io::SnapshotReader& dataset, const base::Scenario& scenario);
/// A full-order replica (the same scenario rerun with a perturbation too small to matter, e.g. a
/// 1 mm change of the initial gap) scored against the full-order run as the ROM is: fills each
/// car's replica_* scores and replica_available. Informational (no threshold): an RMS error of the
/// ROM near the replica's is as close as the full-order model reproduces itself.
void score_replica(const History& fom, const History& replica, double dt, double L, const VerifyOptions& options, VerifyResult& result);

/// The first `steps` rows of every history of `h` (loads, motion, X/L, gap); longer ones only.
void keep_first_steps(History& h, std::size_t steps);
/// The full-order and ROM histories of one scenario brought to one length. Equal: nothing to do
/// (returns ""). Unequal with time.end_at_contact and a single full-order run: each model ended
/// the scenario at its own step of contact, so all three (the baseline too) are cut to the steps
/// both ran, and the returned note says which ended and where. Otherwise InputError naming
/// `fom_file`.
std::string match_lengths(History& fom, History& rom, std::optional<History>& baseline, bool end_at_contact, std::size_t fom_runs,
                          const std::string& fom_file);

/// The step-by-step mean of an ensemble of full-order histories of one scenario (its replicas,
/// `replica: k`): loads, motion, X/L and gap; wall_seconds the members' mean. Where the 2D wake is
/// chaotic, single runs scatter about this mean by more than a ROM's error (docs/verification.md);
/// the mean is the full-order answer an ensemble gives. InputError when the members' cars or
/// numbers of steps differ.
History ensemble_mean(const std::vector<History>& members);
/// After score() against ensemble_mean(members): the ROM against members[0] alone (single_*) and
/// each member against the mean of the others (member_*); sets ensemble_size.
void score_ensemble(const std::vector<History>& members, const History& rom, double dt, double L, const VerifyOptions& options,
                    VerifyResult& result);

/// The quasi-steady baseline along the full-order run (step 2); nullopt when a car has no
/// single-car curve of the dataset's fidelity on its grid.
std::optional<History> quasi_steady_history(const io::SnapshotReader& dataset, const base::Scenario& scenario);

/// One force channel's scores (step 3).
ForceScore score_force(const std::vector<double>& xl_fom, const std::vector<double>& fom, const std::vector<double>& xl_other,
                       const std::vector<double>& other, double dt, double closing_speed, double L, const VerifyOptions& options);

/// Steps 3 and 4 for a ROM history against a full-order one.
VerifyResult score(const History& fom, const History& rom, const std::optional<History>& baseline, double dt, double L,
                   const VerifyOptions& options);

CouplingEffect coupling_effect(const std::vector<double>& xl, const std::vector<double>& fom_coupled, const std::vector<double>& fom_uncoupled,
                               const std::vector<double>& rom_coupled, const std::vector<double>& rom_uncoupled, double dt,
                               const VerifyOptions& options);

/// Per car, at the dataset's snapshots nearest to each X/L of `x_over_L`: the ROM's rebuilt field
/// against the full order's (modes: the model's companion file, rom_io::read_modes). Throws
/// InputError when the dataset has no snapshots or their box is not the modes'.
std::vector<FieldError> field_errors(const io::SnapshotReader& dataset, const base::Scenario& scenario, const rom::Model& model,
                                     const std::vector<rom_io::CarModes>& modes, const std::vector<double>& x_over_L);

}  // namespace overtake::verify
