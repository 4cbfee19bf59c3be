#include "run_loop.hpp"

#include <cstdio>

namespace overtake::coupled {

RunLoop::RunLoop(const base::Scenario& sc, bool resume, long stop_after_steps)
    : folder_(io::checkpoint_folder_path(sc.output.directory, sc.name), sc.output.keep_checkpoints),
      label_("fom " + sc.name),
      resume_(resume),
      stop_after_steps_(stop_after_steps),
      checkpoint_every_(sc.output.checkpoint_every_steps) {}

std::optional<std::filesystem::path> RunLoop::checkpoint_to_resume() const {
  if (!resume_) return std::nullopt;
  return folder_.latest();
}

void RunLoop::start(long first_step, long total_steps, io::ProgressStyle progress) {
  if (first_step > 0) {
    folder_.discard_after(first_step);
  } else {
    if (!folder_.checkpoints().empty() || !folder_.frames().empty())
      std::fprintf(stderr, "overtake fom: a new run: removing the checkpoints of an earlier one in %s (--resume continues it)\n",
                   folder_.directory().c_str());
    folder_.remove();
  }
  total_steps_ = total_steps;
  last_checkpoint_ = first_step;
  bar_.emplace(label_, total_steps, progress);
  bar_->set_resumed_from(first_step);  // the ETA from this process's rate, not from steps done before it
  t0_ = std::chrono::steady_clock::now();
}

bool RunLoop::stop_requested(long done) const { return interrupt_.requested() || (stop_after_steps_ > 0 && done >= stop_after_steps_); }

bool RunLoop::checkpoint_due(long done) const { return done % checkpoint_every_ == 0 && done < total_steps_; }

void RunLoop::checkpointed(long step) {
  folder_.prune();
  last_checkpoint_ = step;
}

std::string RunLoop::interrupted_message(double t, long done) const {
  return "interrupted at t = " + std::to_string(t) + " s (step " + std::to_string(done) +
         "); checkpoint written, `overtake fom --resume` continues the run";
}

double RunLoop::elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

void RunLoop::end_progress() {
  if (bar_) bar_->finish();
}

void RunLoop::finish(bool complete) {
  if (complete) folder_.remove();
}

}  // namespace overtake::coupled
