#include "overtake/training/command.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "overtake/base/error.hpp"
#include "overtake/io/output_claim.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/training/trainer.hpp"

namespace overtake::training {

io::Command add_train_command(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("train", "Fit a reduced-order aero model (POD, DMD with control, Ceres fits) and export it");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto rank = std::make_shared<int>(0);
  auto energy = std::make_shared<double>(0.0);
  auto memory = std::make_shared<double>(0.0);
  auto no_cv = std::make_shared<bool>(false);
  auto progress = std::make_shared<io::ProgressStyle>(io::ProgressStyle::bar);
  cmd->add_option("datasets", *inputs, "Campaign manifests (text files listing dataset paths, one per line) or snapshot dataset files (HDF5). Runs of the 2D "
                  "plan view and of 3D given together train a model that stands for 3D: its map and remainder from the 2D runs, a "
                  "correction from the 3D ones")
      ->required();
  cmd->add_option("--out", *out, "Model file to write (HDF5, at most 20 MB); the report goes beside it")->required();
  auto* r = cmd->add_option("--rank", *rank, "Truncate the POD at this many modes")->check(CLI::PositiveNumber);
  auto* e = cmd->add_option("--energy", *energy, "Truncate the POD at this fraction of the energy, in (0, 1]")
                ->check(CLI::Range(0.0, 1.0));
  r->excludes(e);
  cmd->add_option("--memory-budget", *memory, "Stream the SVD within this many GiB (0: in memory)")->check(CLI::NonNegativeNumber);
  auto svd = std::make_shared<SvdMethod>(SvdMethod::automatic);
  const std::map<std::string, SvdMethod> svd_names{
      {"auto", SvdMethod::automatic}, {"exact", SvdMethod::exact}, {"randomized", SvdMethod::randomized}};
  cmd->add_option("--svd", *svd,
                  "In-memory SVD of the POD: exact (every singular value; minutes for a campaign's fields), randomized "
                  "(the leading 32 modes from a Gaussian sketch, Halko-Martinsson-Tropp) or auto (randomized where the "
                  "sketch is at most a quarter of the data's smaller side)")
      ->transform(CLI::CheckedTransformer(svd_names, CLI::ignore_case))
      ->default_str("auto");
  cmd->add_flag("--no-cross-validation", *no_cv, "Skip leave-one-scenario-out cross-validation");
  auto threads = std::make_shared<int>(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  cmd->add_option("--threads", *threads,
                  "Cross-validation folds fitted at once (default: every core; the model does not depend on it; one "
                  "at a time when the snapshots do not fit the 4 GiB cache)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  auto skip = std::make_shared<double>(TrainOptions{}.skip_start_seconds);
  cmd->add_option("--skip-start", *skip, "Leave out the first SECONDS of every run (the full-order start-up)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  auto remainder = std::make_shared<RemainderModel>(RemainderModel::library);
  const std::map<std::string, RemainderModel> remainder_names{
      {"library", RemainderModel::library}, {"dmdc", RemainderModel::dmdc}, {"none", RemainderModel::none}};
  cmd->add_option("--remainder", *remainder,
                  "What carries the loads the quasi-steady map leaves: library (the training runs' remainders over X/L, "
                  "blended by the start's gap and apparent yaw and the gap's drift since), dmdc (DMD with control driven "
                  "by the cars' lateral velocities) or none (the map alone)")
      ->transform(CLI::CheckedTransformer(remainder_names, CLI::ignore_case))
      ->default_str("library");
  auto drift = std::make_shared<double>(LibraryOptions{}.drift_scale);
  cmd->add_option("--library-drift-scale", *drift,
                  "METRES of the lateral gap's drift since the start that count as one step between runs in the library's "
                  "blend; 0 keys it on the start alone, and then uncoupled and one-way "
                  "runs teach the map only")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  io::add_progress_option(*cmd, *progress);
  auto overwrite = std::make_shared<bool>(false);
  cmd->add_flag("--overwrite", *overwrite, io::kOverwriteHelp);
  return {cmd, [=]() -> int {
            try {
              const std::filesystem::path model(*out);
              const std::string stem = model.stem().string();
              const io::OutputClaim claim(model.parent_path().empty() ? std::filesystem::path(".") : model.parent_path(), stem,
                                          {model.filename().string(), rom_io::modes_path_for(model).filename().string(), stem + "_report"},
                                          *overwrite);
              TrainOptions o;
              if (*rank > 0) o.truncation = Rank{*rank};
              else if (*energy > 0.0) o.truncation = EnergyFraction{*energy};
              o.memory_budget_gib = *memory;
              o.svd = *svd;
              o.threads = *threads;
              o.cross_validation = !*no_cv;
              o.skip_start_seconds = *skip;
              o.progress = *progress;
              o.remainder = *remainder;
              o.library.drift_scale = *drift;
              const TrainResult res = train(io::expand_dataset_inputs(*inputs), *out, o);
              std::printf("overtake train: model %s (%zu cars, %zu datasets) in %.1f s\n", res.model_path.string().c_str(),
                          res.model.cars.size(), res.model.sources.size(), res.seconds);
              std::printf("  modes  %s\n  report %s\n", res.modes_path.string().c_str(), res.report_path.string().c_str());
              for (const auto& w : res.warnings) std::printf("  warning: %s\n", w.c_str());
              if (!res.cross_validation.empty()) {
                std::printf("  leave-one-out RMS error (rms / range):  %-22s %-6s %-18s %-18s %-18s\n", "held-out", "car", "C_D", "C_S", "C_Mz");
                for (const RunError& er : res.cross_validation)
                  std::printf("  %-38s %-22s %-6s %.5f (%.3f)   %.5f (%.3f)   %.5f (%.3f)\n", "", er.scenario.c_str(), er.car.c_str(),
                              er.rms[0], er.normalised[0], er.rms[1], er.normalised[1], er.rms[2], er.normalised[2]);
              }
              if (res.model.corrected())
                std::printf("  fidelity: %s, corrected from %zu %s runs by %zu %s runs (the report's \"Fidelity correction\")\n", res.model.fidelity.c_str(),
                            res.model.sources.size(), res.model.base_fidelity.c_str(), res.model.correction_sources.size(), res.model.fidelity.c_str());
              if (!res.correction_cross_validation.empty()) {
                std::printf("  correction, leave-one-out RMS error / the run's range, base -> corrected:  C_D  C_S  C_L  C_Mx  C_My  C_Mz\n");
                for (const CorrectionError& ce : res.correction_cross_validation) {
                  std::printf("    %-36s %-8s", ce.scenario.c_str(), ce.car.c_str());
                  for (std::size_t i = 0; i < 6; ++i) std::printf("  %.3f->%.3f", ce.base[i], ce.corrected[i]);
                  std::printf("\n");
                }
              }
              return base::to_int(base::ExitCode::ok);
            } catch (const base::InputError& err) {
              std::cerr << "overtake train: error: " << err.what() << "\n";
              return base::to_int(base::ExitCode::bad_input);
            } catch (const base::BadFile& err) {
              std::cerr << "overtake train: error: " << err.what() << "\n";
              return base::to_int(base::ExitCode::bad_input);
            } catch (const base::FileError& err) {  // an output could not be written
              std::cerr << "overtake train: error: " << err.what() << "\n";
              return base::to_int(base::ExitCode::failure);
            }
          }};
}

}  // namespace overtake::training
