#include "overtake/coupled/campaign.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <map>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "overtake/io/checkpoint_folder.hpp"
#include "overtake/io/output_claim.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/interrupt.hpp"
#include "overtake/io/progress.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/io/text_file.hpp"

namespace overtake::coupled {

namespace {

// What a run left in its output: the dataset's (overtaking) or the force file's (single_body)
// "status" attribute ("" when there is none yet, "unreadable" when the file cannot be read), and
// from a dataset its wall time and the steps it holds. One open of the file.
struct LeftBehind {
  std::string status;
  std::optional<double> wall_seconds;
  std::int64_t steps = 0;
  std::string configuration;  ///< the effective configuration the file records
};

LeftBehind left_behind(const std::filesystem::path& dataset, base::ScenarioKind kind) {
  LeftBehind l;
  if (!std::filesystem::exists(dataset)) return l;
  try {
    if (kind == base::ScenarioKind::single_body) {
      const io::h5::File f = io::h5::File::open_any(dataset);
      l.status = f.attribute_string("status");
      l.configuration = f.exists("configuration") ? f.read_string("configuration") : "";
    } else {
      const io::SnapshotReader reader(dataset);
      l.status = reader.run().status;
      l.wall_seconds = reader.run().wall_seconds;
      l.steps = reader.steps();
      l.configuration = reader.run().configuration;
    }
  } catch (const std::exception&) {
    l.status = "unreadable";
  }
  return l;
}

std::string dataset_status(const std::filesystem::path& dataset, base::ScenarioKind kind) { return left_behind(dataset, kind).status; }

// A recorded configuration as a campaign compares it: without its later defaults, the output
// folder and the description (the name and the replica index stay: they make another run).
std::string campaign_comparable(const std::string& yaml_text) {
  YAML::Node n = io::without_later_defaults(YAML::Load(yaml_text));
  for (const char* key : {"output", "description"})
    if (n[key]) n.remove(key);
  return YAML::Dump(n);
}

// The first line where the configuration `recorded` in a run's file differs from the one the
// campaign now gives the run, as "recorded line | now line"; empty when they are the same run.
std::string configuration_change(const std::string& recorded, const std::string& now) {
  std::string a, b;
  try {
    a = campaign_comparable(recorded);
    b = campaign_comparable(now);
  } catch (const YAML::Exception&) {
    return "its recorded configuration is not valid YAML";
  }
  if (a == b) return {};
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga) la = "(end)";
    if (!gb) lb = "(end)";
    if (la != lb || (!ga && !gb)) break;
  }
  return "'" + la + "' in the run's file, '" + lb + "' now";
}

// The configuration recorded in the run's newest checkpoint; empty when it has none.
std::string checkpoint_configuration(const std::vector<std::pair<long, std::filesystem::path>>& checkpoints) {
  if (checkpoints.empty()) return {};
  try {
    const io::h5::File f = io::h5::File::open_any(checkpoints.back().second);
    return f.exists("configuration") ? f.read_string("configuration") : "";
  } catch (const std::exception&) {
    return {};
  }
}

// The checkpoints a run left (<dir>/<scenario>.checkpoints/checkpoint-<step>.h5), as `overtake fom
// --resume` reads them: (step, path), ascending; empty when there are none. Reads only.
std::vector<std::pair<long, std::filesystem::path>> checkpoints_of(const std::filesystem::path& run_dir,
                                                                   const std::string& scenario_name) {
  return io::CheckpointFolder(io::checkpoint_folder_path(run_dir, scenario_name), 1).checkpoints();
}

// The step the last attempt of a run resumed from, from its log ("<name>: resumed from the
// checkpoint at step K", written by overtake fom); 0 when it ran in one go.
long resumed_from_in_log(const std::filesystem::path& log) {
  std::ifstream in(log);
  const std::string marker = "resumed from the checkpoint at step ";
  long step = 0;
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find(marker);
    if (at != std::string::npos) step = std::atol(line.c_str() + at + marker.size());
  }
  return step;
}

// Where a run stands, for `overtake campaign --status`: reads its folder, writes nothing.
void fill_status(CampaignRunResult& r, const base::Scenario& sc, const std::filesystem::path& dir) {
  r.steps_total = std::lround(sc.time.duration / sc.time.step);
  const LeftBehind left = left_behind(r.dataset, sc.kind);
  if (!left.configuration.empty()) {
    const std::string change = configuration_change(left.configuration, sc.effective_yaml);
    if (!change.empty()) {
      r.status = "changed";
      r.steps_done = 0;
      r.message = "its dataset was run with another configuration (" + change + "); a rerun needs --rerun-changed";
      return;
    }
  }
  if (left.status == "complete") {
    r.status = "complete";
    r.steps_done = left.steps > 0 ? static_cast<long>(left.steps) : r.steps_total;
    const long attempt = r.steps_total - resumed_from_in_log(dir / "console.txt");
    if (left.wall_seconds && attempt > 0) {
      r.wall_seconds = *left.wall_seconds;
      r.seconds_per_step = *left.wall_seconds / static_cast<double>(attempt);
    }
    return;
  }
  const auto checkpoints = checkpoints_of(dir, sc.name);
  if (!checkpoints.empty()) {
    r.status = "checkpoint";
    r.steps_done = checkpoints.back().first;
    r.message = "resumes from step " + std::to_string(r.steps_done) + " of " + std::to_string(r.steps_total);
    // A run that stopped on its own says so (its dataset's status): a rerun resumes it, and a
    // diverged one may diverge again (see its log).
    if (left.status == "diverged" || left.status == "interrupted" || left.status == "failed")
      r.message = left.status + " after step " + std::to_string(left.steps) + " (" + (dir / "console.txt").string() + "); " + r.message;
    return;
  }
  r.status = left.status.empty() ? "not started" : left.status;  // e.g. running, before its first checkpoint
}

struct Child {
  pid_t pid = -1;
  std::size_t run = 0;
  std::chrono::steady_clock::time_point start;
};

// Which runs of the campaign remain to run, which resume from a checkpoint, and their kinds.
struct CampaignPlan {
  std::vector<std::size_t> pending;
  std::vector<bool> resume;
  std::vector<bool> overwrite;  ///< a changed run, run anew over its old files
  std::vector<base::ScenarioKind> kinds;
};

// Every run's folder and scenario.yaml; the runs that are invalid, complete (skipped) or pending.
// With options.status_only, where each run stands, and nothing written.
CampaignPlan plan_runs(const io::Study& study, const std::filesystem::path& campaign_file, const CampaignOptions& options,
                       CampaignResult& result) {
  CampaignPlan plan;
  plan.resume.assign(study.runs.size(), false);
  plan.overwrite.assign(study.runs.size(), false);
  plan.kinds.assign(study.runs.size(), base::ScenarioKind::overtaking);
  for (std::size_t i = 0; i < study.runs.size(); ++i) {
    const io::StudyRun& run = study.runs[i];
    CampaignRunResult& r = result.runs[i];
    r.name = run.name;
    if (!run.scenario) {
      r.status = "invalid";
      r.exit_code = 2;
      r.message = run.error;
      continue;
    }
    const base::ScenarioKind kind = run.scenario->kind;
    if (kind != base::ScenarioKind::overtaking && kind != base::ScenarioKind::single_body) {
      r.status = "invalid";
      r.exit_code = 2;
      r.message = "run '" + run.name + "': a campaign runs full-order scenarios (kind overtaking or single_body)";
      continue;
    }
    plan.kinds[i] = kind;
    const std::filesystem::path dir = options.out / run.name;
    // An overtaking run writes its snapshot dataset, a single body its force file (fullorder/cfd/single_body.hpp).
    r.dataset = kind == base::ScenarioKind::single_body ? dir / "forces.h5" : dir / (run.scenario->name + ".h5");
    if (options.status_only) {
      fill_status(r, *run.scenario, dir);
      continue;
    }
    // What the run left must be of the configuration the campaign now gives it: a changed run
    // is refused (its files and scenario.yaml stay as they are) or, when asked, run anew.
    const LeftBehind left = left_behind(r.dataset, kind);
    const auto checkpoints = checkpoints_of(dir, run.scenario->name);
    const std::string recorded = !left.configuration.empty() ? left.configuration : checkpoint_configuration(checkpoints);
    const std::string change = recorded.empty() ? std::string() : configuration_change(recorded, run.scenario->effective_yaml);
    if (!change.empty() && !options.rerun_changed) {
      r.status = "changed";
      r.exit_code = 2;
      r.message = "its " + std::string(left.configuration.empty() ? "checkpoint" : "dataset") + " was run with another configuration (" +
                  change + "): give --rerun-changed to run it again and replace it, or another --out";
      continue;
    }
    std::filesystem::create_directories(dir);
    io::write_text_file(dir / "scenario.yaml", "# effective scenario of campaign run '" + run.name + "' (" + campaign_file.string() + ")\n" +
                                                run.scenario->effective_yaml);
    if (change.empty() && left.status == "complete") {
      r.status = "skipped";
      r.message = "already complete";
      continue;
    }
    plan.overwrite[i] = !change.empty();
    plan.resume[i] = change.empty() && !checkpoints.empty();
    r.resumed = plan.resume[i];
    plan.pending.push_back(i);
  }

  return plan;
}

// The pending runs as a Slurm job array, campaign.sbatch in the campaign folder.
void write_slurm_array(const io::Study& study, const std::filesystem::path& campaign_file, const CampaignOptions& options,
                       const std::filesystem::path& exe, const std::vector<std::size_t>& pending, CampaignResult& result) {
  std::string script = "#!/bin/bash\n# Slurm job array for campaign " + study.name + " (" + campaign_file.string() +
                       "), written by overtake campaign --slurm.\n#SBATCH --job-name=" + study.name + "\n#SBATCH --array=0-" +
                       std::to_string(pending.empty() ? 0 : pending.size() - 1) + "\n#SBATCH --cpus-per-task=" +
                       std::to_string(options.threads_per_run) + "\n#SBATCH --output=" + (options.out / "slurm-%A_%a.log").string() +
                       "\nruns=(";
  for (std::size_t i : pending) script += " " + study.runs[i].name;
  // --resume: a task that was preempted or timed out continues from its checkpoint when requeued
  // (without one it starts from the beginning; a complete run exits at once).
  script += " )\nrun=${runs[$SLURM_ARRAY_TASK_ID]}\nexport OMP_NUM_THREADS=$SLURM_CPUS_PER_TASK\nexec " + exe.string() + " fom \"" +
            options.out.string() + "/$run/scenario.yaml\" --out \"" + options.out.string() + "/$run\" --progress json --threads " +
            std::to_string(options.threads_per_run) + " --resume\n";
  io::write_text_file(options.out / "campaign.sbatch", script);
  for (std::size_t i : pending) {
    result.runs[i].status = "submitted";
    result.runs[i].message = "in " + (options.out / "campaign.sbatch").string();
  }
}

// Starts `overtake fom` on the run in `dir` (its scenario.yaml) as a child process writing its
// console (stdout and stderr) to console.txt there, beside the run's own log.txt; `resume`: it
// continues from its checkpoint.
pid_t start_run(const std::filesystem::path& exe, const std::filesystem::path& dir, int threads_per_run, bool resume, bool overwrite,
                const std::filesystem::path& out_dir) {
  const pid_t pid = ::fork();
  if (pid < 0) throw base::FileError(out_dir.string(), "cannot start a run (fork failed)");
  if (pid == 0) {
    const int fd = ::open((dir / "console.txt").c_str(), O_WRONLY | O_CREAT | (resume ? O_APPEND : O_TRUNC), 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    const std::string scenario = (dir / "scenario.yaml").string(), out = dir.string(), threads = std::to_string(threads_per_run);
    // A run with a checkpoint (interrupted, killed or diverged before) continues from it.
    const char* resume_flag = resume ? "--resume" : overwrite ? "--overwrite" : static_cast<char*>(nullptr);
    ::execl(exe.c_str(), exe.c_str(), "fom", scenario.c_str(), "--out", out.c_str(), "--progress", "json", "--threads", threads.c_str(),
            resume_flag, static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// The pending runs on this machine, options.parallel (or the campaign's, or one per core) at a
// time; Ctrl-C or SIGTERM stops the running ones at a checkpoint and starts no more.
void run_locally(const io::Study& study, const CampaignOptions& options, const std::filesystem::path& exe, const CampaignPlan& plan,
                 CampaignResult& result) {
  const std::vector<std::size_t>& pending = plan.pending;
  const std::vector<bool>& resume = plan.resume;
  const std::vector<base::ScenarioKind>& kinds = plan.kinds;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int parallel = options.parallel > 0 ? options.parallel : (study.parallel > 0 ? study.parallel : static_cast<int>(cores));
  const io::InterruptGuard interrupt;
  io::ProgressBar bar("campaign " + study.name, static_cast<std::int64_t>(pending.size()), io::ProgressStyle::bar);
  std::vector<Child> running;
  std::size_t next = 0, done = 0;
  bool stopping = false;
  while (done < pending.size()) {
    if (interrupt.requested() && !stopping) {
      stopping = true;  // let the runs write what they have, start no more
      result.interrupted = true;
      for (const Child& c : running) ::kill(c.pid, SIGTERM);
      for (std::size_t k = next; k < pending.size(); ++k) {
        result.runs[pending[k]].status = "not started";
        ++done;
      }
      next = pending.size();
      if (done == pending.size()) break;
    }
    while (!stopping && next < pending.size() && static_cast<int>(running.size()) < parallel) {
      const std::size_t i = pending[next++];
      const std::filesystem::path dir = options.out / study.runs[i].name;
      const pid_t pid = start_run(exe, dir, options.threads_per_run, resume[i], plan.overwrite[i], options.out);
      running.push_back({pid, i, std::chrono::steady_clock::now()});
    }
    // Polled: the signal handlers restart a blocking waitpid, so a SIGINT or SIGTERM sent to
    // this process alone (not to its group, as Ctrl-C does) would wait for a run to end.
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t k = 0; k < running.size(); ++k) {
      if (running[k].pid != pid) continue;
      CampaignRunResult& r = result.runs[running[k].run];
      r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - running[k].start).count();
      r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
      const std::string st = dataset_status(r.dataset, kinds[running[k].run]);
      if (r.exit_code == 0 && st == "complete") {
        r.status = "complete";
      } else {
        r.status = r.exit_code == 4 ? "diverged" : r.exit_code == 130 ? "interrupted" : "failed";
        r.message = "exit status " + std::to_string(r.exit_code) + "; see " + (options.out / r.name / "console.txt").string() + " and log.txt";
      }
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      ++done;
      bar.update(static_cast<std::int64_t>(done));
      break;
    }
  }
  bar.finish();
}

// Manifest of the complete datasets, and one CSV row per run.
void write_campaign_tables(const CampaignOptions& options, CampaignResult& result) {
  std::string manifest, table = "run,status,exit_code,wall_seconds,dataset,message\n";
  for (const CampaignRunResult& r : result.runs) {
    if (r.status == "complete" || r.status == "skipped") manifest += std::filesystem::absolute(r.dataset).string() + "\n";
    if (r.status != "complete" && r.status != "skipped" && r.status != "submitted") ++result.failed;
    std::string msg = r.message;
    for (char& c : msg)
      if (c == '"' || c == '\n') c = '\'';
    table += r.name + "," + r.status + "," + std::to_string(r.exit_code) + "," + std::to_string(r.wall_seconds) + "," + r.dataset.string() +
             ",\"" + msg + "\"\n";
  }
  result.manifest = options.out / "manifest.txt";
  io::write_text_file(result.manifest, manifest);
  io::write_text_file(options.out / "campaign.csv", table);
}

}  // namespace

CampaignResult run_campaign(const std::filesystem::path& campaign_file, const CampaignOptions& options) {
  const io::Study study = io::load_study(campaign_file);
  if (study.kind != io::StudyKind::campaign)
    throw base::InputError(campaign_file.string(), "kind", "overtake campaign needs kind 'campaign'");
  if (options.out.empty()) throw base::InputError("command line", "--out", "a campaign needs an output folder");
  if (options.status_only && !std::filesystem::is_directory(options.out))
    throw base::InputError("command line", "--out", "no campaign folder " + options.out.string() + " (nothing has run there)");
  if (!options.status_only) std::filesystem::create_directories(options.out);
  const std::filesystem::path exe = options.executable.empty() ? std::filesystem::read_symlink("/proc/self/exe") : options.executable;

  // One campaign process at a time in the folder (each run writes into a folder of its own).
  std::optional<io::OutputClaim> claim;
  if (!options.status_only) claim.emplace(options.out, study.name, std::vector<std::string>{}, false);
  CampaignResult result;
  result.runs.resize(study.runs.size());
  const CampaignPlan plan = plan_runs(study, campaign_file, options, result);
  if (options.status_only) return result;
  if (options.slurm) write_slurm_array(study, campaign_file, options, exe, plan.pending, result);
  else run_locally(study, options, exe, plan, result);
  write_campaign_tables(options, result);
  return result;
}

}  // namespace overtake::coupled
