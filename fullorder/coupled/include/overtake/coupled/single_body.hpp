// A single body in a uniform stream (scenario kind single_body): the CFD's validation runs.
//
// Writes into the scenario's output folder:
//   forces.h5   time series t, Fx, Fy, Mz, Cd, Cl, Cm, x, y (schema overtake.cfd.forces v1)
//   forces.png  drag and lift coefficients against time
//   forces.h5 /surface_pressure, surface_pressure.png   with output.surface_pressure_every_steps:
//               C_p = p / q at 128 stations along the outline (2D) or the surface's section
//               y = 0 (3D: a car's symmetry line), sampled 1.5 cells outside it every N steps
//               (time, cp [samples x stations], stations, normals, mean_cp over the second half)
//   fields.h5 + fields.xmf   u, v, (3D: w,) p, solid fraction, k, epsilon, nu_t every
//                            output.field_every_steps (ParaView), gathered when the run ends
//   <name>.checkpoints/      checkpoint-<step>.h5 every output.checkpoint_every_steps and at an
//                            interrupt (the last output.keep_checkpoints kept), and the field
//                            frames written so far (frame-<step>.h5); removed when the run is
//                            complete, kept when it was interrupted or diverged, so that
//                            `overtake fom --resume` continues it. A resumed run gives the same
//                            forces, bit for bit, as one that was not stopped.
// Coefficients use the relative stream: q = rho |U_stream - V_body|^2 / 2, drag along the
// relative flow, lift 90 degrees counter-clockwise from it, moment about the body origin
// (positive counter-clockwise), per metre of depth.
#pragma once

#include <filesystem>
#include <string>

#include "overtake/io/progress.hpp"
#include "overtake/base/scenario.hpp"

namespace overtake::coupled {

struct SingleBodyControl {
  io::ProgressStyle progress = io::ProgressStyle::bar;
  int threads = 0;
  bool resume = false;         ///< continue from the last checkpoint, if there is one
  long stop_after_steps = 0;   ///< testing: stop as if interrupted after this many steps (0: never)
};

struct SingleBodySummary {
  double mean_drag = 0.0;      ///< mean C_d over the second half of the run
  double mean_lift = 0.0;
  double rms_lift = 0.0;       ///< rms of C_l about its mean, second half
  double strouhal = 0.0;       ///< f L / U from lift up-crossings, second half (0 if none)
  /// rms of C_d minus its centred moving average over `highpass_window`, over its mean: above
  /// twice the shedding frequency when the body sheds, else above U / L (second half of the run)
  double drag_highpass_rms = 0.0;
  double highpass_window = 0.0;    ///< [s]; 0 when neither shedding nor a speed defines one
  long steps = 0;
  long resumed_from = 0;       ///< the checkpoint's step when resumed, else 0
  std::size_t cells = 0;
  double wall_seconds = 0.0;
  bool diverged = false;
  bool interrupted = false;
  std::string message;
  std::filesystem::path forces_file;
};

SingleBodySummary run_single_body(const base::Scenario& scenario, const SingleBodyControl& control);

}  // namespace overtake::coupled
