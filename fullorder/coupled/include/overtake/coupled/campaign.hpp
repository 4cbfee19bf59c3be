// `overtake campaign`: many full-order runs from a campaign file (docs/scenarios.md), run as
// independent `overtake fom` processes, in parallel on the local cores.
//
// Every run gets a folder <out>/<run name>/ with its effective scenario (scenario.yaml), its log
// (log.txt, written by the run), its console (console.txt: what `overtake fom` printed) and its
// dataset: <scenario name>.h5 for an overtaking scenario, forces.h5 (and
// fields.h5) for a single body (the validation sweeps: data/scenarios/calibration_yaw_3d.yaml). Re-running the campaign skips runs whose dataset
// is complete (status "complete"), continues those that left a checkpoint (interrupted, killed or
// diverged: `overtake fom --resume`, the log appended to) and starts the others again; a run whose scenario is invalid,
// or whose process fails, is reported at the end without stopping the others. The manifest
// <out>/manifest.txt lists the complete datasets, one per line (what `overtake train` reads), and
// <out>/campaign.csv has one row per run. On a cluster: --slurm writes <out>/campaign.sbatch, a
// Slurm job array with one task per run, instead of running anything.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace overtake::coupled {

struct CampaignOptions {
  std::filesystem::path out;          ///< dataset folder (outside the repository)
  int parallel = 0;                   ///< runs at once; 0: the campaign file's value, else the cores
  bool slurm = false;                 ///< write the Slurm job array instead of running
  std::filesystem::path executable;   ///< the overtake binary to run (default /proc/self/exe)
  int threads_per_run = 1;            ///< OpenMP threads of each run
  /// Report where each run stands (complete, the step of its last checkpoint, not started) and an
  /// estimate of the time left, and change nothing: no run, no folder, no manifest.
  bool status_only = false;
  /// Run again, replacing their datasets, the runs whose dataset or checkpoint was written with
  /// another configuration than the campaign now gives them (without it they are refused).
  bool rerun_changed = false;
};

struct CampaignRunResult {
  std::string name;
  std::string status;   ///< complete, skipped, changed, invalid, failed, diverged, interrupted
  int exit_code = 0;
  std::filesystem::path dataset;
  double wall_seconds = 0.0;
  std::string message;
  bool resumed = false;  ///< continued from a checkpoint of an earlier attempt
  long steps_done = 0;   ///< status_only: exchange steps done (complete: all; else the last checkpoint's)
  long steps_total = 0;  ///< status_only: the scenario's exchange steps
  /// status_only, complete runs: wall seconds per step of their last attempt (the dataset's wall
  /// time over the steps after the checkpoint it resumed from, from console.txt); 0 when unknown.
  double seconds_per_step = 0.0;
};

struct CampaignResult {
  std::vector<CampaignRunResult> runs;
  int failed = 0;
  bool interrupted = false;  ///< SIGINT/SIGTERM: the running runs were stopped at a checkpoint, no more started
  std::filesystem::path manifest;
};

CampaignResult run_campaign(const std::filesystem::path& campaign_file, const CampaignOptions& options);

}  // namespace overtake::coupled
