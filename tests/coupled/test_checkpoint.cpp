// Checkpoint and restart of full-order runs (docs/snapshot-schema.md, "Checkpoints and restart"):
// a run stopped and resumed writes the uninterrupted run's dataset bit for bit; a checkpoint of
// another scenario is refused; only the last K checkpoints remain; a killed run leaves no file
// half-written under its final name and resumes.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "overtake/io/checkpoint_folder.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/coupled/coupled_run.hpp"

namespace fs = std::filesystem;
using namespace overtake;

namespace {

const fs::path kScenario = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml";
// Under the test process's scratch folder (TMPDIR, set by the tests' main: not at static initialisation).
const fs::path& root() {
  static const fs::path p = fs::temp_directory_path() / ("overtake_test_checkpoint_" + std::to_string(::getpid()));
  return p;
}

// The reference scenario on the coarse grid: 8 exchange steps of 4 ms, a snapshot every 2 steps,
// a checkpoint every `every` steps.
base::Scenario tiny(const std::string& name, int every = 2, int keep = 2, double wind = -1.0) {
  std::vector<io::Override> o = {{"cfd.grid", YAML::Node("coarse"), "test"},
                                   {"time.duration", YAML::Node(0.032), "test"},
                                   {"time.step", YAML::Node(0.004), "test"},
                                   {"output.snapshot_every_steps", YAML::Node(2), "test"},
                                   {"output.checkpoint_every_steps", YAML::Node(every), "test"},
                                   {"output.keep_checkpoints", YAML::Node(keep), "test"},
                                   {"output.plots", YAML::Node(false), "test"},
                                   {"output.directory", YAML::Node((root() / name).string()), "test"}};
  if (wind >= 0.0) o.push_back({"wind.speed", YAML::Node(wind), "test"});
  return io::load_scenario(kScenario, o);
}

coupled::CoupledSummary run(const base::Scenario& sc, bool resume = false, long stop_after = 0, long diverge_in = 0,
                            io::ProgressStyle progress = io::ProgressStyle::none) {
  coupled::CoupledControl c{progress, 1};
  c.resume = resume;
  c.stop_after_steps = stop_after;
  c.diverge_in_step = diverge_in;
  return coupled::run_coupled(sc, c);
}

fs::path checkpoint_folder(const base::Scenario& sc) { return io::checkpoint_folder_path(sc.output.directory, sc.name); }

std::vector<std::string> names_in(const fs::path& dir, const std::string& prefix) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Every per-step series and every snapshot of two datasets, value for value.
void expect_identical(const fs::path& a, const fs::path& b) {
  const io::SnapshotReader ra(a), rb(b);
  ASSERT_EQ(ra.steps(), rb.steps());
  EXPECT_EQ(ra.time(), rb.time());
  ASSERT_EQ(ra.cars().size(), rb.cars().size());
  for (std::size_t c = 0; c < ra.cars().size(); ++c) {
    EXPECT_EQ(ra.loads(c), rb.loads(c)) << "car " << c;
    EXPECT_EQ(ra.coefficients(c), rb.coefficients(c)) << "car " << c;
    EXPECT_EQ(ra.features(c), rb.features(c)) << "car " << c;
    EXPECT_EQ(ra.state(c), rb.state(c)) << "car " << c;
    EXPECT_EQ(ra.wind(c), rb.wind(c)) << "car " << c;
    ASSERT_EQ(ra.snapshot_steps(c), rb.snapshot_steps(c)) << "car " << c;
    EXPECT_EQ(ra.snapshot_times(c), rb.snapshot_times(c)) << "car " << c;
    io::CarSnapshot sa, sb;
    for (std::int64_t k = 0; k < ra.snapshots(c); ++k) {
      ra.read_snapshot(c, k, sa);
      rb.read_snapshot(c, k, sb);
      EXPECT_EQ(sa.mask, sb.mask);
      EXPECT_EQ(sa.u, sb.u) << "car " << c << " snapshot " << k;
      EXPECT_EQ(sa.v, sb.v);
      EXPECT_EQ(sa.p, sb.p);
      EXPECT_EQ(sa.surface_pressure, sb.surface_pressure);
    }
  }
}

// The uninterrupted two-way run, computed once for the tests that compare with it.
const fs::path& straight_dataset() {
  static const fs::path path = [] {
    const coupled::CoupledSummary r = run(tiny("straight"));
    EXPECT_FALSE(r.diverged || r.interrupted) << r.message;
    EXPECT_EQ(r.steps, 8);
    return r.dataset;
  }();
  return path;
}

}  // namespace

TEST(Checkpoint, StoppedAndResumedRunWritesTheUninterruptedDatasetBitForBit) {
  const fs::path& straight = straight_dataset();
  EXPECT_FALSE(fs::exists(checkpoint_folder(tiny("straight")))) << "a complete run removes its checkpoints";

  const base::Scenario sc = tiny("stopped");
  const coupled::CoupledSummary first = run(sc, false, 5);
  EXPECT_TRUE(first.interrupted);
  EXPECT_EQ(first.steps, 5);
  // The dataset so far is there, marked interrupted, with the checkpoint of the stop.
  EXPECT_EQ(io::SnapshotReader(first.dataset).run().status, "interrupted");
  EXPECT_EQ(io::SnapshotReader(first.dataset).steps(), 5);
  EXPECT_EQ(names_in(checkpoint_folder(sc), "checkpoint-").back(), "checkpoint-000000005.h5");

  testing::internal::CaptureStderr();
  const coupled::CoupledSummary second = run(sc, true, 0, 0, io::ProgressStyle::json);
  const std::string progress = testing::internal::GetCapturedStderr();
  EXPECT_EQ(second.resumed_from, 5);
  // The resumed run's ETA comes from its own rate: (total - done) steps at elapsed / (done - 5)
  // seconds each, not at elapsed / done (which would count the 5 steps before the stop as free).
  const std::size_t line_at = progress.find("{\"task\"");
  ASSERT_NE(line_at, std::string::npos) << progress;
  const std::string line = progress.substr(line_at, progress.find('\n', line_at) - line_at);
  auto field = [&](const std::string& name) {
    const std::size_t at = line.find("\"" + name + "\":");
    EXPECT_NE(at, std::string::npos) << name << " in " << line;
    return at == std::string::npos ? 0.0 : std::stod(line.substr(at + name.size() + 3));
  };
  const double done = field("done"), total = field("total"), elapsed = field("elapsed_s"), eta = field("eta_s");
  ASSERT_GT(done, 5.0) << line;
  ASSERT_GT(elapsed, 0.0) << line;
  EXPECT_NEAR(eta, elapsed / (done - 5.0) * (total - done), 0.05 * eta + 1e-4) << line;
  EXPECT_FALSE(second.diverged || second.interrupted) << second.message;
  EXPECT_EQ(second.steps, 8);
  EXPECT_EQ(io::SnapshotReader(second.dataset).run().status, "complete");
  expect_identical(straight, second.dataset);
  EXPECT_FALSE(fs::exists(checkpoint_folder(sc)));
}

TEST(Checkpoint, OnlyTheLastKCheckpointsRemainAndAResumeFromAnEarlierOneDropsTheRowsAfterIt) {
  // Checkpoints every 2 steps, 2 kept, stopped at step 5: those of steps 4 and 5 remain.
  const base::Scenario sc = tiny("killed");
  run(sc, false, 5);
  const fs::path folder = checkpoint_folder(sc);
  EXPECT_EQ(names_in(folder, "checkpoint-"), (std::vector<std::string>{"checkpoint-000000004.h5", "checkpoint-000000005.h5"}));
  // The dataset's segments, one per checkpoint interval, all stay (they are the dataset).
  EXPECT_EQ(names_in(folder, "segment-"),
            (std::vector<std::string>{"segment-000000001.h5", "segment-000000003.h5", "segment-000000005.h5"}));
  for (const auto& e : fs::directory_iterator(folder)) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  // As if killed after step 5 before its checkpoint: the one of step 4 is the last, and the
  // segment of step 5 is dropped and computed again.
  fs::remove(folder / "checkpoint-000000005.h5");
  const coupled::CoupledSummary r = run(sc, true);
  EXPECT_EQ(r.resumed_from, 4);
  EXPECT_EQ(r.steps, 8);
  expect_identical(straight_dataset(), r.dataset);
}

TEST(Checkpoint, ADivergedRunKeepsItsLastGoodCheckpoint) {
  // Diverged in step 6: no checkpoint at the divergence; those of steps 2 and 4 remain, and the
  // dataset holds the 5 good steps, marked diverged.
  const base::Scenario sc = tiny("diverged");
  const coupled::CoupledSummary r = run(sc, false, 0, 6);
  EXPECT_TRUE(r.diverged);
  EXPECT_EQ(r.steps, 5);
  EXPECT_EQ(names_in(checkpoint_folder(sc), "checkpoint-"), (std::vector<std::string>{"checkpoint-000000002.h5", "checkpoint-000000004.h5"}));
  const io::SnapshotReader dataset(r.dataset);
  EXPECT_EQ(dataset.run().status, "diverged");
  EXPECT_EQ(dataset.steps(), 5);
  // Resumed (the cause removed): from step 4, to the uninterrupted dataset.
  const coupled::CoupledSummary again = run(sc, true);
  EXPECT_EQ(again.resumed_from, 4);
  expect_identical(straight_dataset(), again.dataset);
}

TEST(Checkpoint, ResumeOfAnotherScenarioIsRefusedNamingTheFileAndTheDifference) {
  const base::Scenario sc = tiny("refused");
  run(sc, false, 3);
  const base::Scenario other = tiny("refused", 2, 2, /*wind=*/7.5);
  try {
    run(other, true);
    FAIL() << "a checkpoint of another scenario was accepted";
  } catch (const base::FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("checkpoint-000000003.h5"), std::string::npos) << m;
    EXPECT_NE(m.find("another scenario configuration"), std::string::npos) << m;
    EXPECT_NE(m.find("7.5"), std::string::npos) << m;  // the differing line
  }
  // The refused attempt changed nothing: the right scenario still resumes.
  EXPECT_EQ(run(sc, true).resumed_from, 3);
}

TEST(Checkpoint, AKilledRunLeavesNoHalfWrittenFileAndResumes) {
  // `overtake fom` killed with SIGKILL while it writes checkpoints every step: whatever carries a
  // final name opens, and the run resumes to the uninterrupted dataset.
  const base::Scenario sc = tiny("sigkill", /*every=*/1, /*keep=*/2);
  fs::create_directories(root());
  const fs::path scenario = root() / "sigkill.yaml";
  std::ofstream(scenario) << sc.effective_yaml;
  const fs::path folder = checkpoint_folder(sc);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open((root() / "sigkill-first.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execl(OVERTAKE_BINARY, OVERTAKE_BINARY, "fom", scenario.c_str(), "--progress", "none", "--threads", "1",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once a few checkpoints are there: it is then writing the next ones.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  pid_t ended = 0;
  while (std::chrono::steady_clock::now() < deadline && names_in(folder, "segment-").size() < 3 && ended == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ended = ::waitpid(pid, &status, WNOHANG);
  }
  if (ended == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed:\n" << [] {
    std::ifstream log(root() / "sigkill-first.log");
    std::stringstream text;
    text << log.rdbuf();
    return text.str();
  }();
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos) continue;  // a temporary may be left: it carries no final name
    EXPECT_NO_THROW(io::h5::File::open_any(e.path())) << name;
  }
  EXPECT_FALSE(fs::exists(sc.output.directory / (sc.name + ".h5")));
  // Resumed through the command line, as a campaign does.
  const std::string cmd = std::string(OVERTAKE_BINARY) + " fom " + scenario.string() + " --resume --progress none --threads 1 > " +
                          (root() / "sigkill.log").string() + " 2>&1";
  const int resumed = std::system(cmd.c_str());
  std::ifstream log(root() / "sigkill.log");
  std::stringstream text;
  text << log.rdbuf();
  ASSERT_EQ(resumed, 0) << "the resumed run failed:\n" << text.str();
  EXPECT_NE(text.str().find("resumed from the checkpoint at step"), std::string::npos) << text.str();
  expect_identical(straight_dataset(), sc.output.directory / (sc.name + ".h5"));
  for (const auto& e : fs::directory_iterator(sc.output.directory))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path() << " left behind";
}
