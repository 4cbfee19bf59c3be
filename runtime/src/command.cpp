#include "overtake/runtime/command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "overtake/base/error.hpp"
#include "overtake/io/interrupt.hpp"
#include "overtake/io/output_claim.hpp"
#include "overtake/runtime/output.hpp"
#include "overtake/runtime/study.hpp"
#include "overtake/runtime/sweep.hpp"

namespace overtake::runtime {

namespace {

// One JSON line of the state (realtime pace), formatted into a fixed buffer.
void print_state_line(const RomStudy& s) {
  char buf[4096];
  int len = std::snprintf(buf, sizeof buf, "{\"t\":%.6f,\"cars\":[", s.time());
  for (std::size_t i = 0; i < s.car_count() && len < 3800; ++i) {
    const base::CarPlanarState& c = s.car_state(i);
    const base::AeroLoads& l = s.car_loads(i);
    len += std::snprintf(buf + len, sizeof buf - static_cast<std::size_t>(len),
                         "%s{\"name\":\"%s\",\"x\":%.4f,\"y\":%.4f,\"yaw\":%.6f,\"vx\":%.4f,\"vy\":%.4f,\"yaw_rate\":%.6f,"
                         "\"Fx\":%.3f,\"Fy\":%.3f,\"Mz\":%.3f}",
                         i ? "," : "", s.scenario().overtaking.cars[i].name.c_str(), c.x, c.y, c.yaw, c.vx, c.vy, c.yaw_rate,
                         l.force.x(), l.force.y(), l.moment.z());
  }
  std::snprintf(buf + len, sizeof buf - static_cast<std::size_t>(len), "]}\n");
  std::fputs(buf, stdout);
}

}  // namespace

io::Command add_run_command(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("run", "Real-time overtaking study: ROM aerodynamics + vehicle models");
  auto file = std::make_shared<std::string>();
  auto rom = std::make_shared<std::string>(kDefaultModelPath);
  auto pace = std::make_shared<std::string>("asap");
  auto common = std::make_shared<io::CommonOverrides>();
  auto after_contact = std::make_shared<bool>(false);
  auto other_vehicle = std::make_shared<bool>(false);
  auto overwrite = std::make_shared<bool>(false);
  cmd->add_flag("--overwrite", *overwrite, io::kOverwriteHelp);
  cmd->add_option("scenario", *file, "Scenario file (kind overtaking)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--continue-after-contact", *after_contact,
                "Go on past the first contact of two cars (the study ends there by default: neither model has contact, and "
                "past it the loads are not aerodynamics); the scenario's time.end_at_contact: true still ends it");
  cmd->add_flag("--allow-other-vehicle", *other_vehicle,
                "Run a car whose body (frontal area, wheelbase) differs from the one the model was trained for; every output "
                "then says so. Without it such a car is refused");
  cmd->add_option("--rom", *rom, "Reduced-order model file")->capture_default_str();
  cmd->add_option("--pace", *pace, "asap: as fast as possible; realtime: paced to the wall clock, state as JSON lines on stdout")->capture_default_str()
      ->check(CLI::IsMember({"asap", "realtime"}));
  io::add_common_overrides(*cmd, *common, false);
  return {cmd, [file, rom, pace, common, after_contact, other_vehicle, overwrite]() -> int {
            const base::Scenario sc = io::load_scenario(*file, io::to_overrides(*common));
            const rom::Model model = load_model(*rom);
            const io::OutputClaim claim(sc.output.directory, sc.name, {sc.name + "_rom.h5", sc.name + "_rom.csv", "forces_vs_XL.png", "motion.png"},
                                        *overwrite);
            StudyOptions options;
            options.end_at_contact = !*after_contact;
            options.allow_other_vehicle = *other_vehicle;
            RomStudy study(sc, model, options);
            const bool realtime = *pace == "realtime";
            const io::InterruptGuard interrupt;
            const auto t0 = std::chrono::steady_clock::now();
            long missed = 0;
            double worst_late = 0.0;
            const auto dt = std::chrono::duration<double>(study.time_step());
            while (!study.finished() && !interrupt.requested()) {
              study.step();
              if (!realtime) continue;
              print_state_line(study);
              const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(dt * static_cast<double>(study.steps_done()));
              const auto now = std::chrono::steady_clock::now();
              if (now > deadline) {
                ++missed;
                const double late = std::chrono::duration<double>(now - deadline).count();
                worst_late = std::max(worst_late, late);
                std::printf("{\"deadline_missed\":{\"step\":%ld,\"t\":%.6f,\"late_s\":%.6f}}\n", study.steps_done(), study.time(), late);
              } else {
                std::this_thread::sleep_until(deadline);
              }
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const RunFiles files = write_run_outputs(study, *rom, sc.output.directory, sc.output.plots);
            const StudySummary s = study.summary();
            // In realtime pace stdout carries JSON lines only: the summary goes to stderr.
            std::FILE* text = realtime ? stderr : stdout;
            if (realtime)
              std::printf("{\"end\":{\"steps\":%ld,\"t\":%.6f,\"deadlines_missed\":%ld,\"worst_late_s\":%.6f,\"envelope_steps_outside\":%ld}}\n",
                          s.steps, s.simulated_time, missed, worst_late, s.envelope.steps_any_outside);
            std::fflush(stdout);
            std::fprintf(text, "overtake run %s: %ld steps, %.3f s simulated in %.3f s wall (%.0fx real time), model %s, %s coupling\n",
                         sc.name.c_str(), s.steps, s.simulated_time, wall, wall > 0 ? s.simulated_time / wall : 0.0, rom->c_str(),
                         base::to_string(sc.overtaking.coupling).c_str());
            std::fputs(summary_text(s).c_str(), text);
            if (realtime) std::fprintf(text, "  deadlines missed: %ld of %ld steps (worst %.3f ms late)\n", missed, s.steps, worst_late * 1e3);
            std::fprintf(text, "  wrote %s\n  wrote %s\n", files.hdf5.string().c_str(), files.csv.string().c_str());
            if (!files.forces_png.empty())
              std::fprintf(text, "  wrote %s\n  wrote %s\n", files.forces_png.string().c_str(), files.motion_png.string().c_str());
            if (interrupt.requested()) return base::to_int(base::ExitCode::interrupted);
            return 0;
          }};
}

io::Command add_sweep_command(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("sweep", "A grid of what-if studies on the ROM, in parallel: results table and risk maps");
  auto file = std::make_shared<std::string>();
  auto rom = std::make_shared<std::string>(kDefaultModelPath);
  auto out = std::make_shared<std::string>();
  auto parallel = std::make_shared<int>(0);
  auto overwrite = std::make_shared<bool>(false);
  cmd->add_option("sweep", *file, "Sweep file (kind sweep)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--overwrite", *overwrite, io::kOverwriteHelp);
  cmd->add_option("--rom", *rom, "Reduced-order model file")->capture_default_str();
  cmd->add_option("--out", *out, "Output folder");
  cmd->add_option("--parallel", *parallel, "Worker threads (0: number of cores)")->check(CLI::NonNegativeNumber);
  return {cmd, [file, rom, out, parallel, overwrite]() -> int {
            const io::Study st = io::load_study(*file);
            if (st.kind != io::StudyKind::sweep) throw base::InputError(*file, "kind", "overtake sweep needs kind 'sweep'");
            const rom::Model model = load_model(*rom);
            const std::filesystem::path dir = out->empty() ? std::filesystem::path("out") / st.name : std::filesystem::path(*out);
            const io::OutputClaim claim(dir, st.name, {st.name + "_*"}, *overwrite);
            const int threads = *parallel > 0 ? *parallel : st.parallel;
            const auto t0 = std::chrono::steady_clock::now();
            const std::vector<SweepRow> rows = run_sweep(st, model, threads);
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const SweepFiles files = write_sweep_outputs(st, rows, dir);
            long failed = 0, outside = 0, contact = 0, off_road = 0;
            for (const SweepRow& r : rows) {
              if (!r.error.empty()) {
                ++failed;
                std::printf("run %s failed: %s\n", r.name.c_str(), r.error.c_str());
              }
              if (r.envelope_steps_outside > 0) ++outside;
              if (!std::isnan(r.contact_time)) ++contact;
              if (!std::isnan(r.left_road_time)) ++off_road;
            }
            std::printf("overtake sweep %s: %zu runs in %.2f s (%.1f runs/s), %ld failed\n", st.name.c_str(), rows.size(), wall,
                        wall > 0 ? static_cast<double>(rows.size()) / wall : 0.0, failed);
            if (outside > 0)
              std::printf("warning: %ld of %zu runs left the model's training envelope (column envelope_steps_outside)\n", outside,
                          rows.size());
            if (contact > 0)
              std::printf("warning: in %ld of %zu runs two cars touch (column contact_time); those runs end there\n", contact, rows.size());
            if (off_road > 0)
              std::printf("warning: in %ld of %zu runs a car leaves the road (column left_road_time)\n", off_road, rows.size());
            std::printf("  wrote %s\n", files.csv.string().c_str());
            for (const auto& m : files.maps) std::printf("  wrote %s\n", m.string().c_str());
            return failed > 0 ? base::to_int(base::ExitCode::failure) : 0;
          }};
}

}  // namespace overtake::runtime
