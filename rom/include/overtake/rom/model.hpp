// The reduced-order aerodynamic model of a campaign: per car, a quasi-steady coefficient map of the
// inputs (quasi_steady.hpp), plus either the training runs' remainders blended at the current state
// (remainder_library.hpp) or a linear unsteady remainder identified by DMD with control (Proctor,
// Brunton & Kutz 2016, SIAM J. Appl. Dyn. Syst. 15(1)), or neither:
//
//   C_k     = Q(f_k) + L(f_k) + r_k        force/moment coefficients at exchange step k
//   r_{k+1} = A r_k + B u_k                u_k = [v_y,own / V_app, v_y,partner / V_app] (own motion)
//   a_k     = Q_a(f_k)                     POD amplitudes of the flow and surface-pressure fields
//
// (L = 0 without a library, A = B = 0 without a DMDc.)
// A's eigenvalues lie inside the unit circle (the trainer projects unstable ones), so the
// remainder cannot blow up a run. Model::step allocates nothing: the state carries its buffers.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "overtake/base/conventions.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/rom/quasi_steady.hpp"
#include "overtake/rom/remainder_library.hpp"

namespace overtake::rom {

inline constexpr std::size_t kCoefficients = 6;     ///< C_D, C_S, C_L, C_Mx, C_My, C_Mz
inline constexpr std::size_t kControlInputs = 2;    ///< own and partner lateral velocity over V_app

/// The range of every input seen in training (features columns of the schema).
constexpr base::FeatureRow filled_row(double value) {
  base::FeatureRow row{};
  for (double& x : row) x = value;
  return row;
}

struct Envelope {
  base::FeatureRow min = filled_row(std::numeric_limits<double>::infinity());
  base::FeatureRow max = filled_row(-std::numeric_limits<double>::infinity());
  /// Widens the envelope by one feature row.
  void include(std::span<const double> row);
  /// True when every feature lies within [min - tolerance * range, max + tolerance * range].
  bool contains(const base::FeatureRow& row, double tolerance = 0.0) const;
};

/// A model's correction from the fidelity of its base (the map, remainder and library, learned from
/// the many cheap runs) to the fidelity it stands for (learned from a few costly runs), per
/// coefficient c, in the autoregressive form of Kennedy & O'Hagan (2000, Biometrika 87(1)):
///
///   C_c,high(f) = rho_c C_c,base(f) + delta_c(f),      delta_c = Q(f; d_c)
///
/// with Q the quasi-steady template (quasi_steady.hpp) as the discrepancy's form: an offset and its
/// apparent-yaw terms, and two interaction bumps over X/L that decay with the gap. Why this form
/// and how it is fitted: docs/rom.md, "Multi-fidelity".
struct FidelityCorrection {
  Eigen::VectorXd scale;  ///< rho [6]
  Eigen::MatrixXd map;    ///< d [6, kQuasiSteadyParameters]
  /// The envelope of the features of the high-fidelity runs it was fitted on.
  Envelope envelope;
  bool empty() const { return scale.size() == 0; }
};

/// One car slot of the campaign (cars are matched by their index in scenario order).
struct CarModel {
  std::string name;
  double frontal_area = base::kReferenceArea;  ///< A [m^2]
  double wheelbase = 2.85;                     ///< moment length l [m]
  /// The body it was trained for: length, width, height [m] (0: not recorded, an older file).
  double length = 0.0, width = 0.0, height = 0.0;
  /// FNV-1a 64 (hex) of the plan-view outline file its datasets were run with (empty: not recorded).
  std::string outline_fnv1a64;
  /// FNV-1a 64 (hex) of the surface (STL) file of its datasets' vehicle (empty: not recorded).
  std::string surface_fnv1a64;
  /// Quasi-steady parameters, one row per coefficient: [6, kQuasiSteadyParameters].
  Eigen::MatrixXd coefficient_map;
  /// Quasi-steady maps of the POD amplitudes: [field_rank, P] and [surface_rank, P].
  Eigen::MatrixXd field_amplitude_map;
  Eigen::MatrixXd surface_amplitude_map;
  /// DMDc of the remainder: A [6, 6], B [6, kControlInputs]; eigenvalues of A after stabilisation.
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
  Eigen::VectorXcd eigenvalues;
  int unstable_eigenvalues_projected = 0;
  /// The training runs' remainders over X/L (empty: none).
  RemainderLibrary library;
  /// POD sizes and singular values (the modes themselves are in the companion file).
  std::int64_t field_dofs = 0;
  std::int64_t surface_dofs = 0;
  Eigen::VectorXd field_singular_values;
  Eigen::VectorXd surface_singular_values;
  double field_energy = 0.0;    ///< fraction of the fluctuation energy the kept field modes hold
  double surface_energy = 0.0;
  /// The training envelope of the runs the map and remainder were learned from (those of the
  /// model's base fidelity).
  Envelope envelope;
  /// Empty: the model stands for the fidelity of its training runs.
  FidelityCorrection correction;
};

/// A training dataset the model came from.
struct SourceDataset {
  std::string path;
  std::string scenario;
  std::uint64_t fnv1a64 = 0;  ///< FNV-1a 64 of the file's bytes
  std::uint64_t bytes = 0;
  /// Its scenario inputs (base/scenario_inputs.hpp; NaN: not applicable); empty: not recorded.
  std::vector<double> inputs;
  /// Its leave-one-run-out error, per car: drag, side force, yaw moment as RMS error over the
  /// campaign's full-order peak-to-peak of that load (all its runs; 3 per car, in car order);
  /// empty: trained without cross-validation.
  std::vector<double> cross_validation_error;
};

/// The model's scores on held-out full-order runs (runs it was not trained on), recorded into the
/// model file by `overtake verify --campaign HELDOUT.yaml --record`: what `overtake model info`
/// shows as the model's verification. Each score is verify's (verification/verify.hpp): RMS errors
/// over the full-order peak-to-peak of the load in the X/L window after the low-pass, the
/// quasi-steady baseline's likewise, and the relative errors of the peak yaw angle and lateral
/// displacement.
struct HeldOutVerification {
  /// The scores of one car, in the order of kHeldOutScoreNames.
  static constexpr std::size_t kScores = 8;
  struct Run {
    std::string name;             ///< the campaign's run name
    std::string datasets;         ///< FNV-1a 64 of each full-order dataset scored against (hex, comma-separated)
    int ensemble_size = 1;        ///< full-order runs scored against (their mean)
    bool inside_envelope = true;  ///< the scenario within the model's training envelope
    bool passed = false;          ///< every verify score within its threshold
    std::vector<std::array<double, kScores>> cars;  ///< per car slot
  };
  std::string campaign;       ///< the held-out campaign's name
  std::string recorded_utc;   ///< when it was recorded (ISO 8601)
  std::string build_version;  ///< the overtake build that scored it
  double lowpass_hz = 0.0, window_min = 0.0, window_max = 0.0;
  /// Pass thresholds of the RMS errors: drag, side force, yaw moment (fractions).
  std::array<double, 3> thresholds{};
  std::vector<Run> runs;
  bool empty() const { return runs.empty(); }
};
inline constexpr std::array<const char*, HeldOutVerification::kScores> kHeldOutScoreNames = {
    "drag", "side_force", "yaw_moment", "quasi_steady_drag", "quasi_steady_side_force", "quasi_steady_yaw_moment", "peak_yaw", "peak_lateral"};

/// The per-car state of a running ROM; its buffers are sized once by Model::make_state.
struct RomState {
  Eigen::VectorXd remainder;  ///< r_k [6]
  Eigen::VectorXd next;       ///< scratch for r_{k+1}
  Eigen::VectorXd input;      ///< u_k [kControlInputs]
  Eigen::VectorXd field_amplitudes;    ///< a_k of the flow field POD
  Eigen::VectorXd surface_amplitudes;  ///< a_k of the surface-pressure POD
  /// Apply the model's fidelity correction (false: its base fidelity's answer, the 2D-only ROM that
  /// verify sets beside a 3D-corrected one). No effect on a model without a correction.
  bool correction = true;
  /// Evaluate the POD amplitude maps every step (for a field or surface-pressure reconstruction).
  /// A study that needs the loads alone turns this off: the maps cost 70 % of a step.
  bool amplitudes = true;
  /// Whether the DMDc remainder moves: false when its A and B are zero (a model whose remainder
  /// is the library or none), whose remainder then stays zero and is not stepped.
  bool dynamic_remainder = true;
  /// The remainder's propagators over one exchange step of K model steps (K > 1, a dynamic
  /// remainder: A^K and (A^(K-1) + ... + I) B, the inputs held over the exchange); empty: A, B.
  Eigen::MatrixXd A_exchange, B_exchange;
  /// The study's start (lateral gap [m], apparent yaw [rad] at its first step with a partner): the
  /// remainder library's key. NaN until then.
  double start_gap = std::numeric_limits<double>::quiet_NaN();
  double start_yaw = std::numeric_limits<double>::quiet_NaN();
};

struct Model {
  double time_step = 0.0;         ///< exchange step the DMDc was identified at [s]
  double reference_length = 5.0;  ///< L of X/L [m]
  std::string settings;           ///< effective training settings (YAML text)
  std::vector<CarModel> cars;
  /// The runs its map and remainder were trained on (of its base fidelity where it has a correction).
  std::vector<SourceDataset> sources;
  /// The runs its fidelity correction was fitted on (of the model's fidelity; empty without one).
  /// Their cross_validation_error: per car, the corrected model's leave-one-run-out RMS error of
  /// the six loads (drag, side force, lift, roll, pitch, yaw moment) over the run's own
  /// peak-to-peak of the load, when trained with cross-validation of two or more such runs.
  std::vector<SourceDataset> correction_sources;
  /// The fidelity its outputs stand for, as its training datasets name it ("plan-view-2d", "3d").
  std::string fidelity = "plan-view-2d";
  /// With a fidelity correction (every car slot has one): the fidelity of the runs its map and
  /// remainder come from, which the correction lifts to `fidelity`; empty without one.
  std::string base_fidelity;
  bool corrected() const { return !base_fidelity.empty(); }
  /// FNV-1a 64 of its companion modes file's bytes (0: none recorded: a model written without
  /// modes, or a file of schema version < 3).
  std::uint64_t modes_fnv1a64 = 0;
  /// When and by which build it was trained (empty in a model being trained: the writer stamps
  /// them); kept when the file is rewritten (a recorded verification, an upgrade).
  std::string trained_utc, trained_build_version;
  /// The file it was read from (empty: a model in memory, being trained or built by a test).
  std::string file;
  /// Its held-out verification (empty: none recorded).
  HeldOutVerification held_out;

  /// The state of car `car` for a study whose exchange step is `steps_per_exchange` of the model's.
  RomState make_state(std::size_t car, int steps_per_exchange = 1) const;
  /// K when `exchange_step` is K >= 1 times the model's step (within 1e-9), 0 otherwise. The map,
  /// the library and the correction do not depend on the step; the DMDc remainder is stepped K
  /// times at once (make_state).
  int steps_per_exchange(double exchange_step) const;
  /// Coefficients of car `car` at this step for features `f`, and advances `state` one exchange
  /// step. Allocates nothing. Also fills state.field_amplitudes / surface_amplitudes.
  base::AeroCoefficients step(std::size_t car, const base::CarFeatures& f, RomState& state) const;
  /// The quasi-steady part alone.
  base::AeroCoefficients quasi_steady_coefficients(std::size_t car, const base::CarFeatures& f) const;
};

/// What makes `model` unusable (a non-finite or empty array, a non-positive time step, an empty
/// envelope), as one sentence naming the car and the array; empty when it is usable. The trainer
/// refuses to write such a model, the reader to open one.
std::string model_problem(const Model& model);

QuasiSteadyInputs quasi_steady_inputs(const base::CarFeatures& f);
QuasiSteadyInputs quasi_steady_inputs(std::span<const double> feature_row);
/// u_k of the DMDc remainder from a car's features.
std::array<double, kControlInputs> control_inputs(const base::CarFeatures& f);

}  // namespace overtake::rom
