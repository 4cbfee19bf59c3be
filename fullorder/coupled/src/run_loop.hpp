// What both full-order drivers (coupled_run.cpp, single_body.cpp) do around their steps, in one
// place. Not a public header.
//   - the checkpoint folder <output>/<scenario>.checkpoints/: a resumed run continues from its
//     newest checkpoint and drops what came after it; a new run removes an earlier run's files
//     (with a word on stderr); a complete run removes the folder, an interrupted or diverged
//     one keeps it;
//   - Ctrl-C and SIGTERM (io::InterruptGuard) and the testing stop after N steps: the run stops
//     between two steps, where its state is consistent, with a checkpoint;
//   - the periodic checkpoints (output.checkpoint_every_steps, the last keep_checkpoints kept);
//   - the progress bar and the wall time;
//   - log.txt in the output folder, as a CFD case keeps one: the effective configuration, the
//     start, a line every output.log_every_steps steps (what the driver reports: time, Courant
//     number, continuity residual, loads), the end and its status. A resumed run appends to it.
#pragma once

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "overtake/base/scenario.hpp"
#include "overtake/io/checkpoint_folder.hpp"
#include "overtake/io/interrupt.hpp"
#include "overtake/io/progress.hpp"

namespace overtake::coupled {

class RunLoop {
 public:
  /// `resume`: look for a checkpoint to continue from; `stop_after_steps` (testing): stop as if
  /// interrupted once that many steps are done (0: never).
  RunLoop(const base::Scenario& scenario, bool resume, long stop_after_steps);
  ~RunLoop();
  RunLoop(const RunLoop&) = delete;
  RunLoop& operator=(const RunLoop&) = delete;

  const io::CheckpointFolder& folder() const { return folder_; }
  /// The newest checkpoint when the run is to resume and has one.
  std::optional<std::filesystem::path> checkpoint_to_resume() const;
  /// The run starts after step `first_step` (0: from the beginning): the folder is made ready
  /// for it, and the loop's clock, progress bar and checkpoint count start here.
  void start(long first_step, long total_steps, io::ProgressStyle progress);

  /// Before step `done` + 1: is the run to stop (interrupt or the testing stop)?
  bool stop_requested(long done) const;
  /// After `done` steps: is a periodic checkpoint due (never after the last step)?
  bool checkpoint_due(long done) const;
  /// A checkpoint was written after step `step`; older ones beyond the kept count are removed.
  void checkpointed(long step);
  long last_checkpoint() const { return last_checkpoint_; }
  /// The message of a run stopped before step `done` + 1 at time t [s].
  std::string interrupted_message(double t, long done) const;

  /// After `done` steps: is a log line due (every output.log_every_steps, and the last step)?
  bool log_due(long done) const { return done % log_every_ == 0 || done == total_steps_; }
  /// One line into log.txt, flushed.
  void log(const std::string& line);
  /// The end of the run: its status ("complete", "interrupted", "diverged"), the steps done and
  /// the message, into log.txt.
  void log_end(const std::string& status, long steps, const std::string& message);

  io::ProgressBar& progress() { return *bar_; }
  /// Wall time since start() [s].
  double elapsed() const;
  /// The last step is done (or the run stopped): the progress bar's last line.
  void end_progress();
  /// The run's outputs are written: a complete run's checkpoint folder goes, an interrupted or
  /// diverged one keeps it (its last good checkpoint and what goes with it).
  void finish(bool complete);

 private:
  void open_log(long first_step);

  io::CheckpointFolder folder_;
  std::string label_;
  bool resume_;
  long stop_after_steps_;
  long checkpoint_every_;
  long log_every_;
  const base::Scenario& scenario_;
  std::FILE* log_ = nullptr;
  long total_steps_ = 0;
  long last_checkpoint_ = 0;
  io::InterruptGuard interrupt_;
  std::optional<io::ProgressBar> bar_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace overtake::coupled
