// The `overtake` executable: a thin dispatcher. Every subcommand is owned by its module.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "overtake/base/build_info.hpp"
#include "overtake/io/command.hpp"
#include "overtake/base/error.hpp"
#include "overtake/coupled/calibrate.hpp"
#include "overtake/coupled/command.hpp"
#include "overtake/coupled/coupled_run.hpp"
#include "overtake/coupled/geometry.hpp"
#include "overtake/design/command.hpp"
#include "overtake/runtime/command.hpp"
#include "overtake/runtime/model_info.hpp"
#include "overtake/serve/command.hpp"
#include "overtake/training/command.hpp"
#include "overtake/vehicle_io/command.hpp"
#include "overtake/verify/command.hpp"

namespace {

// An MPI launcher (mpirun, mpiexec, srun) starts every rank with its size in the environment. The
// commands run on one process (its threads: --threads), so N copies would run the same command
// into the same outputs: refused, naming the variable that says so.
void refuse_mpi_launch() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* value = std::getenv(name);
    if (value == nullptr) continue;
    char* end = nullptr;
    const long ranks = std::strtol(value, &end, 10);
    if (end == value || ranks <= 1) continue;
    throw overtake::base::NotAvailable(std::string("started as ") + value + " MPI ranks (" + name + "=" + value +
                                       "): the commands run on one process, whose threads share the work (--threads N); the flow "
                                       "solver library runs across ranks (docs/scaling.md), the commands do not. Run it without the MPI launcher");
  }
}

}  // namespace

int main(int argc, char** argv) {
  using overtake::base::ExitCode;
  CLI::App app{"overtake: overtaking cars in crosswind - coupled URANS + multibody full-order model, reduced-order model "
               "and real-time runtime.\nExit status: 0 ok, 1 failure (an output could not be written, say), 2 bad input (unusable input file included), 3 not available yet, 4 diverged, "
               "5 verification thresholds exceeded, 130 interrupted."};
  app.set_version_flag("--version", std::string("overtake ") + overtake::base::kBuildVersion);
  app.require_subcommand(1);

  std::vector<overtake::io::Command> commands;
  commands.push_back(overtake::coupled::add_fom_command(app));
  // `campaign design` first: a parsed subcommand of `campaign` runs instead of it.
  overtake::io::Command campaign = overtake::coupled::add_campaign_command(app);
  commands.push_back(overtake::design::add_design_command(*campaign.app));
  commands.push_back(overtake::design::add_suggest_command(*campaign.app));
  commands.push_back(campaign);
  commands.push_back(overtake::coupled::add_calibrate_command(app));
  commands.push_back(overtake::training::add_train_command(app));
  commands.push_back(overtake::runtime::add_run_command(app));
  commands.push_back(overtake::runtime::add_sweep_command(app));
  commands.push_back(overtake::runtime::add_model_command(app));
  // Verify reruns the full order through the coupled driver when it is given no dataset.
  commands.push_back(overtake::verify::add_verify_command(app, [](const overtake::base::Scenario& sc, overtake::io::ProgressStyle progress) {
    const overtake::coupled::CoupledSummary s = overtake::coupled::run_coupled(sc, {progress, 1});
    if (s.diverged || s.interrupted)
      throw overtake::base::FileError(s.dataset.string(), "the full-order rerun stopped: " + s.message);
    return s.dataset;
  }));
  commands.push_back(overtake::vehicle_io::add_vehicle_command(app));
  commands.push_back(overtake::coupled::add_geometry_command(app));
  commands.push_back(overtake::serve::add_serve_command(app));
  // `check` makes every check a run makes before it starts.
  commands.push_back(overtake::io::add_check_command(app, [](const overtake::base::Scenario& sc) {
    overtake::vehicle_io::check_vehicles(sc);
    overtake::coupled::check_full_order(sc);
  }));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : overtake::base::to_int(ExitCode::bad_input);
  }
  for (const auto& c : commands) {
    if (!c.app->parsed()) continue;
    try {
      refuse_mpi_launch();
      return c.run();
    } catch (const overtake::base::InputError& e) {
      std::cerr << "overtake " << c.app->get_name() << ": error: " << e.what() << "\n";
      return overtake::base::to_int(ExitCode::bad_input);
    } catch (const overtake::base::NotAvailable& e) {
      std::cerr << "overtake " << c.app->get_name() << ": not available: " << e.what() << "; nothing was run\n";
      return overtake::base::to_int(ExitCode::not_available);
    } catch (const overtake::base::BadFile& e) {
      std::cerr << "overtake " << c.app->get_name() << ": error: " << e.what() << "\n";
      return overtake::base::to_int(ExitCode::bad_input);
    } catch (const overtake::base::FileError& e) {
      std::cerr << "overtake " << c.app->get_name() << ": error: " << e.what() << "\n";
      return overtake::base::to_int(ExitCode::failure);
    } catch (const std::exception& e) {
      std::cerr << "overtake " << c.app->get_name() << ": failed: " << e.what() << "\n";
      return overtake::base::to_int(ExitCode::failure);
    }
  }
  return overtake::base::to_int(ExitCode::bad_input);
}
