#include "run_loop.hpp"

#include <cstdio>
#include <ctime>
#include <string>

#include "overtake/base/build_info.hpp"
#include "overtake/base/error.hpp"

namespace overtake::coupled {

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  gmtime_r(&now, &t);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &t);
  return text;
}

}  // namespace

RunLoop::RunLoop(const base::Scenario& sc, bool resume, long stop_after_steps)
    : folder_(io::checkpoint_folder_path(sc.output.directory, sc.name), sc.output.keep_checkpoints),
      label_("fom " + sc.name),
      resume_(resume),
      stop_after_steps_(stop_after_steps),
      checkpoint_every_(sc.output.checkpoint_every_steps),
      log_every_(sc.output.log_every_steps),
      scenario_(sc) {}

RunLoop::~RunLoop() {
  if (log_) std::fclose(log_);
}

std::optional<std::filesystem::path> RunLoop::checkpoint_to_resume() const {
  if (!resume_) return std::nullopt;
  // A damaged newest checkpoint (a disk error, a copy cut short) gives way to the one before it.
  std::vector<std::string> skipped;
  const auto intact = folder_.latest_intact(skipped);
  for (const std::string& s : skipped)
    std::fprintf(stderr, "overtake fom: checkpoint %s; resuming from an earlier one\n", s.c_str());
  if (!intact && !skipped.empty())
    throw base::BadFile(folder_.directory().string(), "no intact checkpoint to resume from (" + skipped.front() + ")");
  return intact;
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
  open_log(first_step);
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

void RunLoop::open_log(long first_step) {
  std::filesystem::create_directories(scenario_.output.directory);
  const std::filesystem::path path = scenario_.output.directory / "log.txt";
  log_ = std::fopen(path.c_str(), first_step > 0 ? "a" : "w");
  if (!log_) throw base::FileError(path.string(), "cannot write the run's log");
  const std::string what = first_step > 0 ? "resumed from the checkpoint at step " + std::to_string(first_step) : std::string("started");
  std::fprintf(log_, "overtake fom %s (overtake %s): %s at %s UTC\n", scenario_.name.c_str(), base::kBuildVersion, what.c_str(),
               utc_now().c_str());
  if (first_step == 0) {
    std::fprintf(log_, "effective configuration:\n");
    std::string yaml = scenario_.effective_yaml;
    std::size_t at = 0;
    while (at < yaml.size()) {
      const std::size_t end = yaml.find('\n', at);
      std::fprintf(log_, "  %s\n", yaml.substr(at, end == std::string::npos ? std::string::npos : end - at).c_str());
      if (end == std::string::npos) break;
      at = end + 1;
    }
  }
  std::fflush(log_);
}

void RunLoop::log(const std::string& line) {
  if (!log_) return;
  std::fprintf(log_, "%s\n", line.c_str());
  std::fflush(log_);
}

void RunLoop::log_end(const std::string& status, long steps, const std::string& message) {
  if (!log_) return;
  std::fprintf(log_, "end: %s after %ld of %ld steps, %.1f s wall, %s UTC%s%s\n", status.c_str(), steps, total_steps_, elapsed(),
               utc_now().c_str(), message.empty() ? "" : ": ", message.c_str());
  std::fflush(log_);
}

double RunLoop::elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

void RunLoop::end_progress() {
  if (bar_) bar_->finish();
}

void RunLoop::finish(bool complete) {
  if (complete) folder_.remove();
}

}  // namespace overtake::coupled
