// Synthetic snapshot datasets (schema overtake.snapshots v1) from known closed forms, so that the
// trainer can be tested against known answers before and independently of the full-order solver.
//
// Two cars pass at constant speeds (car 2 overtaking on car 1's +y side) from X/L = start to end
// while each car is driven sideways by a prescribed sinusoidal lateral velocity (the "forced
// motion" that excites the unsteady remainder). Features come from base::car_features, the same
// function the coupled writer and the runtime use. Then, per car:
//   coefficients  C = Q(f; p_true) + r,  r_{k+1} = A_true r_k + B_true u_k   (+ optional noise)
//   flow field    [u; v; p](x, y) = sum_{k<4} a_k(f) Phi_k(x, y)            (rank 4 after the mean)
//   surface p     p_s(s) = q (Cp0(s) + beta Cp1(s) + b(f) Cp2(s))           (rank 3 after the mean)
// with Q the ROM's own quasi-steady form (rom/quasi_steady.hpp), so its fit has a known answer.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace overtake::training {

struct SyntheticDatasetOptions {
  std::string scenario = "synthetic";
  double crosswind_speed = 10.0;   ///< toward +y [m/s]
  double lateral_spacing = 1.0;    ///< initial gap between the cars' facing sides [m]
  double speed_1 = 20.0;           ///< car 1 (overtaken) [m/s]
  double speed_2 = 30.0;           ///< car 2 (overtaking) [m/s]
  double x_over_L_start = -6.0;
  double x_over_L_end = 2.0;
  double time_step = 0.01;         ///< [s]
  int snapshot_every_steps = 4;
  int nx = 24;                     ///< sampling box cells along body x
  int ny = 12;                     ///< along body y
  int n_stations = 32;
  double lateral_velocity_amplitude = 0.5;  ///< forced lateral motion [m/s]
  double lateral_motion_frequency = 0.6;    ///< [Hz]
  double coefficient_noise = 0.0;  ///< std of white noise added to every coefficient
  double field_noise = 0.0;        ///< std of white noise added to u, v [m/s] and p / q
  std::uint32_t seed = 1;
  /// Recorded in the configuration (`replica: k`) when > 0: a replica of the same scenario, which
  /// the trainer groups with it (docs/rom.md). The data do not depend on it.
  int replica = 0;
  /// The coupling mode the dataset records. The motion is prescribed either way; "forced" (the
  /// default), "uncoupled" or "one-way" say so, and the trainer keeps such runs out of its
  /// remainder library.
  std::string coupling = "forced";
  /// The fidelity the dataset records ("plan-view-2d" or "3d": a synthetic stand-in for a run of
  /// another solver), and a discrepancy planted into its coefficients, per coefficient c:
  /// C_c = discrepancy_scale[c] C_c,closed form + Q(f; discrepancy_map row c) (rom::FidelityCorrection's
  /// form). Empty: none.
  std::string fidelity = "plan-view-2d";
  std::vector<double> discrepancy_scale;  ///< [6]
  Eigen::MatrixXd discrepancy_map;        ///< [6, kQuasiSteadyParameters]
};

/// The closed forms a dataset was made from.
struct SyntheticTruth {
  std::vector<Eigen::MatrixXd> coefficient_map;  ///< per car [6, kQuasiSteadyParameters]
  Eigen::MatrixXd A;                             ///< [6, 6]
  Eigen::MatrixXd B;                             ///< [6, 2]
  int field_rank = 4;
  int surface_rank = 3;
};

SyntheticTruth synthetic_truth();

/// Writes a dataset to `path` (atomic) and returns its truth.
SyntheticTruth make_synthetic_dataset(const SyntheticDatasetOptions& options, const std::filesystem::path& path);

}  // namespace overtake::training
