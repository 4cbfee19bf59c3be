// Campaigns: parallel runs, one deliberately bad scenario reported without stopping the others,
// a manifest of the datasets, a re-run that skips what is complete, single-body sweeps, and a
// campaign stopped by a signal.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "overtake/base/error.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/coupled/campaign.hpp"

namespace fs = std::filesystem;
using namespace overtake;

namespace {

// A tiny base scenario: the reference one on the coarse grid for 40 ms.
fs::path write_tiny_base(const fs::path& dir) {
  const fs::path base = dir / "base.yaml";
  std::ifstream in(fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string vehicle = (fs::path(OVERTAKE_SOURCE_DIR) / "data/vehicles/sedan.yaml").string();
  for (std::size_t p = s.find("../vehicles/sedan.yaml"); p != std::string::npos; p = s.find("../vehicles/sedan.yaml"))
    s.replace(p, std::string("../vehicles/sedan.yaml").size(), vehicle);
  s.replace(s.find("duration: 4.0"), std::string("duration: 4.0").size(), "duration: 0.04");
  s.replace(s.find("step: 0.001 "), std::string("step: 0.001 ").size(), "step: 0.004 ");
  s.replace(s.find("grid: default"), std::string("grid: default").size(), "grid: coarse");
  std::ofstream(base) << s;
  return base;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST(Campaign, BadRunIsReportedTheOthersFinishAndARerunSkipsThem) {
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_campaign_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "campaign.yaml";
  coupled::CampaignOptions o;
  o.out = dir / "out";
  o.executable = OVERTAKE_BINARY;
  const fs::path base = write_tiny_base(dir);
  std::ofstream(file) << "kind: campaign\nname: tiny\nbase: " << base.string()
                      << "\nparallel: 2\ngrid:\n  wind.speed: [6.0, -1.0, 9.0]\nruns:\n  - {name: uncoupled, set: {coupling: uncoupled}}\n";
  const coupled::CampaignResult r = coupled::run_campaign(file, o);
  ASSERT_EQ(r.runs.size(), 4u);
  EXPECT_EQ(r.runs[0].status, "complete") << r.runs[0].message;
  EXPECT_EQ(r.runs[1].status, "invalid");
  EXPECT_NE(r.runs[1].message.find("wind.speed"), std::string::npos) << r.runs[1].message;
  EXPECT_EQ(r.runs[2].status, "complete") << r.runs[2].message;
  EXPECT_EQ(r.runs[3].status, "complete") << r.runs[3].message;
  EXPECT_EQ(r.failed, 1);
  std::ifstream manifest(r.manifest);
  int lines = 0;
  for (std::string line; std::getline(manifest, line);) {
    ++lines;
    EXPECT_NO_THROW(io::SnapshotReader{line}) << line;
  }
  EXPECT_EQ(lines, 3);
  EXPECT_EQ(io::SnapshotReader(r.runs[3].dataset).run().coupling, "uncoupled");
  // Again: the complete runs are skipped.
  const coupled::CampaignResult again = coupled::run_campaign(file, o);
  EXPECT_EQ(again.runs[0].status, "skipped");
  EXPECT_EQ(again.runs[3].status, "skipped");
  // The cluster route writes a job array for what is left to run (nothing here but the bad run).
  o.slurm = true;
  const coupled::CampaignResult slurm = coupled::run_campaign(file, o);
  EXPECT_TRUE(fs::exists(o.out / "campaign.sbatch"));
}

TEST(Campaign, ARunThatLeftACheckpointIsResumed) {
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_campaign_resume_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "campaign.yaml";
  std::ofstream(file) << "kind: campaign\nname: resume\nbase: " << write_tiny_base(dir).string()
                      << "\nruns:\n  - {name: only, set: {coupling: uncoupled, output.plots: false}}\n";
  coupled::CampaignOptions o;
  o.out = dir / "out";
  o.executable = OVERTAKE_BINARY;
  // The job array script (which also writes the run's folder and scenario) resumes every task.
  o.slurm = true;
  coupled::run_campaign(file, o);
  EXPECT_NE(read_text(o.out / "campaign.sbatch").find("--resume"), std::string::npos);
  // The run stopped after 3 of its 10 steps, as the campaign would have started it.
  const fs::path run = o.out / "only";
  const std::string cmd = std::string(OVERTAKE_BINARY) + " fom " + (run / "scenario.yaml").string() + " --out " + run.string() +
                          " --progress none --threads 1 --stop-after-steps 3 > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 130);
  o.slurm = false;
  // --status reads where the run stands and changes nothing.
  fs::remove(o.out / "campaign.csv");
  coupled::CampaignOptions status = o;
  status.status_only = true;
  const coupled::CampaignResult before = coupled::run_campaign(file, status);
  ASSERT_EQ(before.runs.size(), 1u);
  EXPECT_EQ(before.runs[0].status, "checkpoint") << before.runs[0].message;
  EXPECT_EQ(before.runs[0].steps_done, 3);
  EXPECT_EQ(before.runs[0].steps_total, 10);
  // ... and says that the run stopped (here by --stop-after-steps; a diverged run the same way).
  EXPECT_NE(before.runs[0].message.find("interrupted after step 3"), std::string::npos) << before.runs[0].message;
  EXPECT_FALSE(fs::exists(o.out / "campaign.csv")) << "--status wrote the campaign table";
  coupled::CampaignOptions nowhere = status;
  nowhere.out = dir / "never_run";
  EXPECT_THROW(coupled::run_campaign(file, nowhere), base::InputError);
  EXPECT_FALSE(fs::exists(nowhere.out));

  const coupled::CampaignResult r = coupled::run_campaign(file, o);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].status, "complete") << r.runs[0].message;
  EXPECT_TRUE(r.runs[0].resumed);
  EXPECT_NE(read_text(run / "console.txt").find("resumed from the checkpoint at step 3"), std::string::npos) << read_text(run / "console.txt");
  EXPECT_EQ(io::SnapshotReader(r.runs[0].dataset).steps(), 10);
  // Complete now, with the pace of its last attempt: the dataset's wall time over steps 4-10.
  const coupled::CampaignResult after = coupled::run_campaign(file, status);
  EXPECT_EQ(after.runs[0].status, "complete");
  EXPECT_EQ(after.runs[0].steps_done, 10);
  const std::optional<double> wall = io::SnapshotReader(r.runs[0].dataset).run().wall_seconds;
  ASSERT_TRUE(wall.has_value());
  EXPECT_DOUBLE_EQ(after.runs[0].seconds_per_step, *wall / 7.0);
}

TEST(Campaign, RunsSingleBodyScenariosAndSkipsThemWhenComplete) {
  // A validation sweep is a campaign too (data/scenarios/calibration_yaw_3d.yaml): a single body
  // writes forces.h5 in its run folder, whose status attribute says whether it is complete.
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_campaign_single_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "campaign.yaml";
  std::ofstream(file) << "kind: campaign\nname: cylinders\nbase: " << (fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/cylinder_re100.yaml").string()
                      << "\nparallel: 2\nruns:\n"
                         "  - {name: fixed, set: {cfd.grid: coarse, time.step: 0.02, time.duration: 0.1, output.plots: false}}\n"
                         "  - {name: faster, set: {cfd.grid: coarse, time.step: 0.02, time.duration: 0.1, stream.speed: 1.5, output.plots: false}}\n";
  coupled::CampaignOptions o;
  o.out = dir / "out";
  o.executable = OVERTAKE_BINARY;
  const coupled::CampaignResult r = coupled::run_campaign(file, o);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const coupled::CampaignRunResult& run : r.runs) {
    EXPECT_EQ(run.status, "complete") << run.name << ": " << run.message;
    EXPECT_EQ(run.dataset.filename(), "forces.h5");
  }
  EXPECT_EQ(r.failed, 0);
  EXPECT_EQ(read_text(r.manifest), fs::absolute(r.runs[0].dataset).string() + "\n" + fs::absolute(r.runs[1].dataset).string() + "\n");
  const coupled::CampaignResult again = coupled::run_campaign(file, o);
  EXPECT_EQ(again.runs[0].status, "skipped");
  EXPECT_EQ(again.runs[1].status, "skipped");
  fs::remove_all(dir);
}

TEST(Campaign, ATerminatedCampaignStopsItsRunAtACheckpointAndStartsNoOther) {
  // SIGTERM to the campaign process alone (a scheduler, `kill PID`; Ctrl-C reaches the whole
  // process group instead): the running run writes its checkpoint, the next is not started, and
  // the command exits with the interrupted status.
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_campaign_term_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "campaign.yaml", out = dir / "out";
  std::ofstream(file) << "kind: campaign\nname: long\nbase: " << (fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/cylinder_re100.yaml").string()
                      << "\nparallel: 1\nruns:\n"
                         "  - {name: first, set: {cfd.grid: coarse, time.step: 0.02, time.duration: 100, output.plots: false}}\n"
                         "  - {name: second, set: {cfd.grid: coarse, time.step: 0.02, time.duration: 100, output.plots: false}}\n";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(OVERTAKE_BINARY, OVERTAKE_BINARY, "campaign", file.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the first run reports steps, then stop the campaign.
  bool stepping = false;
  for (int k = 0; k < 600 && !stepping; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stepping = fs::exists(out / "first/console.txt") && read_text(out / "first/console.txt").find("\"done\":") != std::string::npos;
  }
  ASSERT_TRUE(stepping) << "the first run never started stepping";
  ::kill(pid, SIGTERM);
  int status = 0;
  pid_t ended = 0;
  for (int k = 0; k < 300 && ended == 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ended = ::waitpid(pid, &status, WNOHANG);
  }
  if (ended == 0) {
    ::kill(-pid, SIGKILL);
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    FAIL() << "the campaign did not stop within 30 s of SIGTERM";
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string table = read_text(out / "campaign.csv");
  EXPECT_NE(table.find("first,interrupted,130"), std::string::npos) << table;
  EXPECT_NE(table.find("second,not started"), std::string::npos) << table;
  EXPECT_FALSE(fs::exists(out / "second/console.txt")) << "the second run was started";
  bool checkpoint = false;
  for (const auto& e : fs::recursive_directory_iterator(out / "first"))
    checkpoint = checkpoint || e.path().filename().string().rfind("checkpoint-", 0) == 0;
  EXPECT_TRUE(checkpoint) << "the stopped run left no checkpoint to resume from";
  fs::remove_all(dir);
}

TEST(Campaign, ARunWhoseConfigurationChangedIsRefusedOrRunAgainOnRequest) {
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_campaign_changed_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "campaign.yaml";
  coupled::CampaignOptions o;
  o.out = dir / "out";
  o.executable = OVERTAKE_BINARY;
  const fs::path base = write_tiny_base(dir);
  auto write_campaign = [&](const char* toward) {
    std::ofstream(file) << "kind: campaign\nname: changed\nbase: " << base.string() << "\nruns:\n  - {name: a, set: {wind.blows_toward_deg: "
                        << toward << "}}\n";
  };
  write_campaign("90");
  ASSERT_EQ(coupled::run_campaign(file, o).runs[0].status, "complete");
  const fs::path run = o.out / "a";
  const std::string scenario_before = read_text(run / "scenario.yaml");
  const auto dataset_time = fs::last_write_time(run / "changed_a.h5");

  write_campaign("-90");
  const coupled::CampaignResult refused = coupled::run_campaign(file, o);
  EXPECT_EQ(refused.runs[0].status, "changed");
  EXPECT_NE(refused.runs[0].message.find("blows_toward_deg"), std::string::npos) << refused.runs[0].message;
  EXPECT_NE(refused.runs[0].message.find("--rerun-changed"), std::string::npos) << refused.runs[0].message;
  EXPECT_EQ(refused.failed, 1);
  EXPECT_EQ(read_text(run / "scenario.yaml"), scenario_before) << "scenario.yaml no longer matches its dataset";
  EXPECT_EQ(fs::last_write_time(run / "changed_a.h5"), dataset_time);

  coupled::CampaignOptions status = o;
  status.status_only = true;
  const coupled::CampaignResult st = coupled::run_campaign(file, status);
  EXPECT_EQ(st.runs[0].status, "changed");
  EXPECT_EQ(st.runs[0].steps_done, 0);

  o.rerun_changed = true;
  const coupled::CampaignResult rerun = coupled::run_campaign(file, o);
  EXPECT_EQ(rerun.runs[0].status, "complete") << rerun.runs[0].message;
  EXPECT_NE(io::SnapshotReader(run / "changed_a.h5").run().configuration.find("blows_toward_deg: -90"), std::string::npos);
  fs::remove_all(dir);
}
