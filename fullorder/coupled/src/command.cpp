#include "overtake/coupled/command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "overtake/io/output_claim.hpp"
#include "overtake/io/checkpoint_folder.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/progress.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/coupled/scenario_flow.hpp"
#include "overtake/coupled/single_body.hpp"
#include "overtake/coupled/campaign.hpp"
#include "overtaking_flow.hpp"
#include "overtake/coupled/compare.hpp"
#include "overtake/io/car_series_io.hpp"
#include "overtake/coupled/coupled_run.hpp"

namespace overtake::coupled {

namespace {

void print_comparison(const std::filesystem::path& dataset, const std::filesystem::path& other, const std::vector<double>& window) {
  CompareOptions co;
  if (window.size() == 2) {
    co.window_min = window[0];
    co.window_max = window[1];
  }
  std::printf("against %s (%.0f Hz low-pass, %.2g <= X/L <= %.2g; RMS difference / this run's peak-to-peak):\n", other.c_str(), co.lowpass_hz,
              co.window_min, co.window_max);
  // Both runs 3D: all six loads are the flow's; otherwise the three the plan view computes.
  const io::SnapshotRunInfo mine = io::SnapshotReader(dataset).run(), theirs = io::SnapshotReader(other).run();
  std::vector<std::size_t> loads(kPlanViewLoads.begin(), kPlanViewLoads.end());
  if (mine.fidelity == "3d" && theirs.fidelity == "3d") loads = {0, 1, 2, 3, 4, 5};
  const std::vector<CarDifference> differences = compare_runs(dataset, other, co);
  for (const CarDifference& d : differences) {
    std::printf("  %-8s", d.car.c_str());
    for (std::size_t c : loads) std::printf("  %s %6.2f %%", kCompareLoads[c], 100 * d.rms[c]);
    std::printf("\n");
  }
  // The same scenario on another grid of the same fidelity: the grid check.
  if (mine.fidelity == theirs.fidelity && mine.grid != theirs.grid) {
    const std::vector<std::string> sensitive = grid_sensitive_loads(differences, loads);
    std::printf("grid check (%s grid against %s): ", mine.grid.c_str(), theirs.grid.c_str());
    if (sensitive.empty()) {
      std::printf("no load differs by more than %.0f %% of its peak-to-peak\n", 100 * kGridSensitiveFraction);
    } else {
      std::printf("grid-sensitive (more than %.0f %% of the peak-to-peak):", 100 * kGridSensitiveFraction);
      for (std::size_t i = 0; i < sensitive.size(); ++i) std::printf("%s %s", i ? "," : "", sensitive[i].c_str());
      std::printf("\n");
    }
  }
}

// Whether `forces` is a single-body run's committed forces file with status complete.
bool single_body_complete(const std::filesystem::path& forces) {
  if (!std::filesystem::exists(forces)) return false;
  try {
    return io::h5::File::open(forces, "overtake.cfd.forces", 1).attribute_string("status") == "complete";
  } catch (const std::exception&) {
    return false;
  }
}

// What `overtake fom` was given on the command line.
struct FomArguments {
  std::string file;
  io::CommonOverrides common;
  bool resume = false;
  bool overwrite = false;
  int threads = 1;
  io::ProgressStyle progress = io::ProgressStyle::bar;
  std::string compare;
  long stop_after = 0;
  std::vector<double> window;
};

int fom_overtaking(const base::Scenario& sc, const FomArguments& a) {
  const std::filesystem::path dataset = sc.output.directory / (sc.name + ".h5");
  const std::filesystem::path checkpoints = io::checkpoint_folder_path(sc.output.directory, sc.name);
  if (a.resume && !std::filesystem::exists(checkpoints) && std::filesystem::exists(dataset)) {
    std::string status;
    try {
      status = io::SnapshotReader(dataset).run().status;
    } catch (const std::exception&) {
      status = "unreadable";
    }
    if (status == "complete") {
      std::printf("%s: nothing to resume, the run is complete\ndataset: %s\n", sc.name.c_str(), dataset.c_str());
      if (!a.compare.empty()) {
        print_comparison(dataset, a.compare, a.window);
        if (sc.output.plots) {
          std::vector<double> y0;
          std::vector<std::string> labels;
          for (std::size_t i = 0; i < sc.overtaking.cars.size(); ++i) {
            y0.push_back(sc.overtaking.cars[i].y);
            labels.push_back(base::car_label(sc.overtaking, i));
          }
          write_run_plots(sc.name, base::to_string(sc.overtaking.coupling), sc.cfd.grid, io::plot_series(dataset, y0), a.compare,
                          sc.output.directory, labels);
          std::printf("plots (with %s overlaid): %s, %s\n", a.compare.c_str(), (sc.output.directory / "forces_vs_XL.png").c_str(),
                      (sc.output.directory / "motion.png").c_str());
        }
      }
      return 0;
    }
  }
  check_overtaking_available(sc);  // before anything is claimed or written
  // A resumed run continues its own files; a new one claims them, refusing an earlier run's
  // dataset or checkpoints unless told to replace them.
  const io::OutputClaim claim(sc.output.directory, sc.name,
                              a.resume ? std::vector<std::string>{}
                                       : std::vector<std::string>{sc.name + ".h5", checkpoints.filename().string(), "forces_vs_XL.png", "motion.png"},
                              a.overwrite);
  CoupledControl control{a.progress, a.threads};
  control.resume = a.resume;
  control.stop_after_steps = a.stop_after;
  control.compare = a.compare;
  const CoupledSummary r = run_coupled(sc, control);
  if (a.resume && r.resumed_from == 0)
    std::printf("%s: no checkpoint in %s: started from the beginning\n", sc.name.c_str(), checkpoints.c_str());
  else if (r.resumed_from > 0)
    std::printf("%s: resumed from the checkpoint at step %ld\n", sc.name.c_str(), r.resumed_from);
  std::printf("%s: %ld steps on %zu cells in %.1f s (%.3g x real time)\n", sc.name.c_str(), r.steps, r.cells, r.wall_seconds,
              r.realtime_factor);
  std::printf("flow steps per exchange %.2f; minimum lateral clearance %.3f m\ndataset: %s\n", r.mean_substeps, r.min_clearance,
              r.dataset.c_str());
  if (r.ended_at_contact)
    std::printf("cars %s touch at t = %.3f s: the run ended there (time.end_at_contact)\n", r.contact_cars.c_str(), r.contact_time);
  else if (!std::isnan(r.contact_time))
    std::printf("cars %s touch at t = %.3f s: the steps after it are not aerodynamics (no contact model)\n",
                r.contact_cars.c_str(), r.contact_time);
  if (r.diverged) {
    std::fprintf(stderr, "overtake fom: diverged: %s\n", r.message.c_str());
    return base::to_int(base::ExitCode::diverged);
  }
  if (r.interrupted) {
    std::fprintf(stderr, "overtake fom: %s\n", r.message.c_str());
    return base::to_int(base::ExitCode::interrupted);
  }
  if (!a.compare.empty()) print_comparison(r.dataset, a.compare, a.window);
  return 0;
}

int fom_single_body(const base::Scenario& sc, const FomArguments& a) {
  const std::filesystem::path checkpoints = io::checkpoint_folder_path(sc.output.directory, sc.name);
  if (a.resume && !std::filesystem::exists(checkpoints) && single_body_complete(sc.output.directory / "forces.h5")) {
    std::printf("%s: nothing to resume, the run is complete\nforces: %s\n", sc.name.c_str(),
                (sc.output.directory / "forces.h5").c_str());
    return 0;
  }
  const io::OutputClaim claim(sc.output.directory, sc.name,
                              a.resume ? std::vector<std::string>{}
                                       : std::vector<std::string>{"forces.h5", "fields.h5", "fields.xmf", checkpoints.filename().string()},
                              a.overwrite);
  coupled::SingleBodyControl control{a.progress, a.threads};
  control.resume = a.resume;
  control.stop_after_steps = a.stop_after;
  const coupled::SingleBodySummary r = coupled::run_single_body(sc, control);
  if (a.resume && r.resumed_from == 0)
    std::printf("%s: no checkpoint in %s: started from the beginning\n", sc.name.c_str(), checkpoints.c_str());
  else if (r.resumed_from > 0)
    std::printf("%s: resumed from the checkpoint at step %ld\n", sc.name.c_str(), r.resumed_from);
  std::printf("%s: %ld steps on %zu cells in %.1f s\n", sc.name.c_str(), r.steps, r.cells, r.wall_seconds);
  // Strouhal from lift up-crossings: "not available" when the run is too short to shed or does not shed.
  std::string strouhal = "not available (no shedding in the run's second half)";
  if (r.strouhal > 0.0) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4f", r.strouhal);
    strouhal = text;
  }
  std::printf("mean Cd %.4f  rms Cl %.4f  Strouhal %s  drag high-pass rms %.3g %% of mean (moving average over %.3g s removed)\n",
              r.mean_drag, r.rms_lift, strouhal.c_str(), 100.0 * r.drag_highpass_rms, r.highpass_window);
  std::printf("forces: %s\n", r.forces_file.c_str());
  if (r.diverged) {
    std::fprintf(stderr, "overtake fom: diverged: %s (forces up to there are in %s)\n", r.message.c_str(), r.forces_file.c_str());
    return base::to_int(base::ExitCode::diverged);
  }
  if (r.interrupted) {
    std::fprintf(stderr, "overtake fom: %s\n", r.message.c_str());
    return base::to_int(base::ExitCode::interrupted);
  }
  return 0;
}

int run_fom(const FomArguments& a) {
  if (a.window.size() == 2 && !(a.window[0] < a.window[1]))
    throw base::InputError("--compare-window", "MIN MAX", "expected MIN < MAX, got " + std::to_string(a.window[0]) + " " +
                                                           std::to_string(a.window[1]));
  const base::Scenario sc = io::load_scenario(a.file, io::to_overrides(a.common));
  // The turbulence model's coefficients, echoed as the run starts (they are the defaults
  // of cfd::RngKEpsilonCoefficients; docs/cfd.md).
  if (sc.kind != base::ScenarioKind::vehicle_only && sc.cfd.turbulence == base::TurbulenceModel::rng_k_epsilon)
    std::printf("%s: %s\n", sc.name.c_str(), scenario_flow_options(sc, 1).k_epsilon.describe().c_str());
  if (sc.kind == base::ScenarioKind::vehicle_only)
    throw base::InputError(a.file, "kind", "overtake fom runs 'overtaking' or 'single_body' scenarios; use overtake vehicle");
  if (sc.kind == base::ScenarioKind::overtaking) return fom_overtaking(sc, a);
  return fom_single_body(sc, a);
}

}  // namespace

void check_full_order(const base::Scenario& sc) {
  if (sc.kind != base::ScenarioKind::overtaking) return;
  check_overtaking_available(sc);
  OvertakingFlow::check_time_step(sc);
  if (sc.cfd.dimension == 3) {
    const auto [cells, bytes] = OvertakingFlow::grid_size_3d(sc);
    std::printf("# 3D grid '%s': %zu cells (%.2f M), about %.1f GiB of memory\n", sc.cfd.grid.c_str(), cells, 1e-6 * static_cast<double>(cells),
                bytes / 1073741824.0);
  }
}

io::Command add_fom_command(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("fom", "Full-order run: coupled URANS + vehicle models (or a single body in a stream)");
  auto a = std::make_shared<FomArguments>();
  cmd->add_option("scenario", a->file, "Scenario file (kind overtaking or single_body)")->required()->check(CLI::ExistingFile);
  io::add_common_overrides(*cmd, a->common);
  cmd->add_flag("--resume", a->resume,
                "Continue from the last checkpoint in <output>/<scenario>.checkpoints (docs/snapshot-schema.md); "
                "without one, start from the beginning");
  cmd->add_flag("--overwrite", a->overwrite, io::kOverwriteHelp)->excludes("--resume");
  // Testing (hidden): stop as if interrupted after N exchange steps (flow steps of a single-body
  // run), writing a checkpoint.
  cmd->add_option("--stop-after-steps", a->stop_after, "")->check(CLI::NonNegativeNumber)->group("");
  cmd->add_option("--threads", a->threads,
                  "OpenMP threads (0: all cores). Default 1: with the other cores busy, OpenMP's spinning threads made a run "
                  "10 times slower on the 2-core box; use more only on idle cores")->check(CLI::NonNegativeNumber);
  cmd->add_option("--compare", a->compare,
                  "An earlier result of the same cars (e.g. the uncoupled run, or the run at twice the exchange step): overlaid "
                  "in the plots, and their force differences printed")
      ->check(CLI::ExistingFile);
  cmd->add_option("--compare-window", a->window, "X/L range of the --compare differences: MIN MAX (default -2 2)")
      ->expected(2)
      ->needs("--compare")
      ->check(CLI::Number);
  io::add_progress_option(*cmd, a->progress);
  return {cmd, [a]() -> int { return run_fom(*a); }};
}

namespace {

// `overtake campaign --status`: one row per run, then the totals and the time left.
void print_campaign_status(const CampaignResult& r, int parallel) {
  std::printf("%-40s %-12s %15s %10s  %s\n", "run", "status", "steps", "s/step", "message");
  long done = 0, total = 0, complete = 0;
  double paced_seconds = 0.0, paced_steps = 0.0;
  for (const CampaignRunResult& run : r.runs) {
    char steps[32] = "", pace[16] = "";
    if (run.steps_total > 0) std::snprintf(steps, sizeof steps, "%ld/%ld", run.steps_done, run.steps_total);
    if (run.seconds_per_step > 0.0) std::snprintf(pace, sizeof pace, "%.3f", run.seconds_per_step);
    std::printf("%-40s %-12s %15s %10s  %s\n", run.name.c_str(), run.status.c_str(), steps, pace, run.message.c_str());
    done += run.steps_done;
    total += run.steps_total;
    if (run.status == "complete") ++complete;
    if (run.seconds_per_step > 0.0) {
      paced_seconds += run.seconds_per_step * static_cast<double>(run.steps_total);
      paced_steps += static_cast<double>(run.steps_total);
    }
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int at_once = parallel > 0 ? parallel : static_cast<int>(cores);
  std::printf("%ld of %zu runs complete; %ld of %ld exchange steps done (%.1f %%)", complete, r.runs.size(), done, total,
              total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 0.0);
  if (paced_steps > 0.0 && done < total) {
    const double left = static_cast<double>(total - done) * paced_seconds / paced_steps / at_once;
    std::printf("; about %s left with %d at once, at the complete runs' %.3f s per step", io::format_duration(left).c_str(), at_once,
                paced_seconds / paced_steps);
  }
  std::printf("\n");
}

}  // namespace

io::Command add_campaign_command(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("campaign", "Many full-order runs from a campaign file, in parallel, resumable");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto parallel = std::make_shared<int>(0);
  auto slurm = std::make_shared<bool>(false);
  // Not required at parse time: `overtake campaign design ...` has neither (checked below).
  cmd->add_option("campaign", *file, "Campaign file (kind campaign)")->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Dataset folder (outside the repository)");
  cmd->add_option("--parallel", *parallel, "Runs at once (0: number of cores)")->check(CLI::NonNegativeNumber);
  auto* slurm_flag = cmd->add_flag("--slurm", *slurm, "Write a Slurm job array script for the runs instead of running them here");
  auto status = std::make_shared<bool>(false);
  cmd->add_flag("--status", *status,
                "Report where each run stands (complete, its last checkpoint, not started) and the time left at the "
                "complete runs' pace; runs nothing and writes nothing (safe beside a running campaign)")
      ->excludes(slurm_flag);
  auto rerun_changed = std::make_shared<bool>(false);
  cmd->add_flag("--rerun-changed", *rerun_changed,
                "Run again, replacing their files, the runs whose dataset or checkpoint was written with another configuration "
                "than the campaign file now gives them (without it such runs are refused, their files kept)");
  return {cmd, [file, out, parallel, slurm, status, rerun_changed]() -> int {
            if (file->empty() || out->empty())
              throw base::InputError("command line", file->empty() ? "campaign" : "--out",
                                     "give a campaign file and --out DIR (or `overtake campaign design DESIGN.yaml --out CAMPAIGN.yaml`)");
            CampaignOptions o;
            o.rerun_changed = *rerun_changed;
            o.out = *out;
            o.parallel = *parallel;
            o.slurm = *slurm;
            o.status_only = *status;
            if (o.status_only) {
              const CampaignResult r = run_campaign(*file, o);
              print_campaign_status(r, o.parallel);
              return 0;
            }
            const CampaignResult r = run_campaign(*file, o);
            std::printf("%-40s %-12s %6s %10s  %s\n", "run", "status", "exit", "wall [s]", "dataset / message");
            for (const CampaignRunResult& run : r.runs)
              std::printf("%-40s %-12s %6d %10.1f  %s\n", run.name.c_str(), run.status.c_str(), run.exit_code, run.wall_seconds,
                          (run.message.empty() ? run.dataset.string() : run.message).c_str());
            std::printf("manifest: %s\n", r.manifest.c_str());
            if (r.interrupted) {
              std::fprintf(stderr, "overtake campaign: interrupted; rerun the same command to resume\n");
              return base::to_int(base::ExitCode::interrupted);
            }
            if (r.failed > 0) {
              std::fprintf(stderr, "overtake campaign: %d of %zu runs did not complete\n", r.failed, r.runs.size());
              return base::to_int(base::ExitCode::failure);
            }
            return 0;
          }};
}

}  // namespace overtake::coupled
