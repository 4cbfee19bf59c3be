// `overtake train`: from a campaign of snapshot datasets to one ROM file, its companion file of
// field modes, and a training report. Steps (one function each in trainer.cpp):
//   1. read the datasets (per car: features, coefficients; snapshots streamed on demand);
//   2. per car: POD of the flow fields ([u; v; p / (rho U_ref)], mask applied) in memory or
//      streaming within the memory budget, and of the surface pressure; project the snapshots;
//   3. per car: quasi-steady maps (Ceres) of the six coefficients over every step and of the POD
//      amplitudes over the snapshot steps;
//   4. per car: DMDc of the remainder C - Q(f) driven by the cars' own lateral motion, with the
//      eigenvalue check;
//   5. leave-one-scenario-out cross-validation: steps 2-4 on all runs but one, the ROM run through
//      the held-out one (Model::step), errors of drag, side force and yaw moment;
//   6. the final model on every run; model file, modes file, report (markdown and PNG plots).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "overtake/io/progress.hpp"
#include "overtake/rom/model.hpp"
#include "overtake/training/dmd.hpp"
#include "overtake/training/fidelity_correction.hpp"
#include "overtake/training/pod.hpp"
#include "overtake/training/quasi_steady_fit.hpp"

namespace overtake::training {

/// What carries the remainder r = C - Q(f) that the quasi-steady map leaves.
enum class RemainderModel {
  library,  ///< the training runs' remainders over X/L, blended at the start's gap and apparent yaw
            ///< and the gap's drift since (rom/remainder_library.hpp); forced-motion runs teach
            ///< the map only
  dmdc,     ///< a DMD with control driven by the cars' lateral velocities (r_{k+1} = A r_k + B u_k)
  none,     ///< no remainder: the quasi-steady map alone
};

/// The remainder library's settings (rom::RemainderLibrary holds what they mean).
struct LibraryOptions {
  double dx = 0.01;          ///< X/L spacing of the tables [-] (5 cm for a 5 m car)
  double gap_scale = 0.5;    ///< [m]: the campaign's spacing step
  double yaw_scale = 0.15;   ///< [rad]: about the apparent-yaw step of 4 m/s of crosswind at 20 m/s
  double nugget = 0.05;
  /// s_d [m] of the gap's drift since the start; 0: keyed on the start alone, and runs on
  /// prescribed straight paths (uncoupled, one-way) teach the map only.
  double drift_scale = 0.5;
  double reach = -1.0;       ///< R [-]; < 0: chosen by leave-one-run-out among 0, 0.25, 0.5, 1, 2, 4
  double cutoff_hz = 10.0;   ///< zero-phase low-pass of the remainders before tabulation [Hz]
};

/// The in-memory SVD of the POD (pod.hpp).
enum class SvdMethod {
  automatic,   ///< randomized where its sketch is at most a quarter of min(rows, snapshots), else exact
  exact,       ///< BDCSVD, every singular value
  randomized,  ///< Halko-Martinsson-Tropp sketch of rank max_streaming_rank + oversampling
};

struct TrainOptions {
  Truncation truncation = EnergyFraction{0.999};  ///< POD truncation (fields and surface pressure)
  double memory_budget_gib = 0.0;  ///< > 0: stream the field SVD within this budget [GiB]; 0: in memory
  int max_streaming_rank = 32;     ///< modes carried by the streaming SVD, and modes the randomized one finds
  SvdMethod svd = SvdMethod::automatic;
  RandomizedOptions randomized;    ///< its rank is max_streaming_rank
  bool cross_validation = true;
  /// Cross-validation folds fitted at once (with the final fit): the result does not depend on it.
  int threads = 1;
  int max_mapped_modes = 6;        ///< POD amplitudes that get a quasi-steady map (the first ones)
  double reference_speed = 20.0;   ///< U_ref of the pressure scaling in the field vector [m/s]
  /// Leading part of every run left out [s]: the full-order runs start impulsively and ramp their
  /// loads into the vehicles over their first 0.2 s (fullorder/coupled), which no ROM should learn.
  double skip_start_seconds = 0.2;
  QuasiSteadyFitOptions fit;
  EigenvalueCheck eigenvalues;
  RemainderModel remainder = RemainderModel::library;
  LibraryOptions library;
  /// The fit of the fidelity correction, with datasets of two fidelities (fidelity_correction.hpp).
  CorrectionFitOptions correction;
  io::ProgressStyle progress = io::ProgressStyle::none;
  bool write_report = true;
};

/// Errors of the ROM on one held-out run and car: index 0 drag, 1 side force, 2 yaw moment.
struct RunError {
  std::string scenario;
  std::string car;
  std::array<double, 3> rms{};         ///< RMS coefficient error
  std::array<double, 3> normalised{};  ///< RMS error / (max - min) of the full-order coefficient
  std::array<double, 3> max_abs{};
  double field_error = 0.0;            ///< mean relative L2 error of the predicted flow field
};

/// The fidelity correction on one high-fidelity run and car, held out of the correction's fit:
/// the RMS error of each of the six coefficients (C_D, C_S, C_L, C_Mx, C_My, C_Mz) over the run's
/// own peak-to-peak of it, of the base model alone and of the corrected model.
struct CorrectionError {
  std::string scenario;
  std::string car;
  std::array<double, 6> base{};
  std::array<double, 6> corrected{};
};

struct TrainResult {
  rom::Model model;
  std::vector<RunError> cross_validation;
  /// With runs of two fidelities: the correction's leave-one-run-out scores (one entry per
  /// high-fidelity run and car; empty with runs of one high-fidelity scenario or without
  /// cross-validation) and its fit on them all (in-sample, the same scores).
  std::vector<CorrectionError> correction_cross_validation;
  std::vector<CorrectionError> correction_fit;
  std::filesystem::path model_path, modes_path, report_path;
  double seconds = 0.0;
  std::vector<std::string> warnings;  ///< e.g. unstable eigenvalues projected
};

TrainResult train(const std::vector<std::filesystem::path>& datasets, const std::filesystem::path& model_path,
                  const TrainOptions& options);

}  // namespace overtake::training
