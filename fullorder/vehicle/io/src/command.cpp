#include "overtake/vehicle_io/command.hpp"

#include <cstdio>
#include <memory>
#include <numbers>

#include "overtake/io/output_claim.hpp"
#include "overtake/vehicle/vehicle.hpp"
#include "overtake/vehicle_io/run_io.hpp"
#include "overtake/vehicle_io/spec_io.hpp"

namespace overtake::vehicle_io {

void check_vehicles(const base::Scenario& sc) {
  auto check = [&](const base::CarOptions& car, const base::RoadOptions& road) {
    if (car.vehicle_file.empty()) return;
    const vehicle::VehicleSpec spec = load_vehicle_spec(car.vehicle_file);
    try {
      const vehicle::Vehicle model(spec, vehicle::vehicle_options(car, road, sc.time.step));
    } catch (const base::InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw base::InputError(car.vehicle_file.string(), "", "car '" + car.name + "': " + e.what());
    }
  };
  if (sc.kind == base::ScenarioKind::overtaking)
    for (const base::CarOptions& c : sc.overtaking.cars) check(c, sc.overtaking.road);
  if (sc.kind == base::ScenarioKind::vehicle_only) check(sc.vehicle_only.car, sc.vehicle_only.road);
}

io::Command add_vehicle_command(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("vehicle", "Drive the vehicle model alone under given loads (kind: vehicle_only)");
  auto file = std::make_shared<std::string>();
  auto common = std::make_shared<io::CommonOverrides>();
  cmd->add_option("scenario", *file, "Scenario file of kind vehicle_only, e.g. data/scenarios/vehicle_step_side_force.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  io::add_common_overrides(*cmd, *common, false);
  auto overwrite = std::make_shared<bool>(false);
  cmd->add_flag("--overwrite", *overwrite, io::kOverwriteHelp);
  return {cmd, [file, common, overwrite]() -> int {
            const base::Scenario sc = io::load_scenario(*file, io::to_overrides(*common));
            if (sc.kind != base::ScenarioKind::vehicle_only)
              throw base::InputError(*file, "kind", "overtake vehicle needs kind 'vehicle_only', got '" + base::to_string(sc.kind) + "'");
            const io::OutputClaim claim(sc.output.directory, sc.name, {"vehicle.h5", "vehicle.csv", "vehicle.png"}, *overwrite);
            const VehicleRunSummary s = run_vehicle_only(sc);
            constexpr double deg = 180.0 / std::numbers::pi;
            const auto& e = s.equilibrium;
            std::printf("overtake vehicle: %s, %.3f s in %ld steps of %.4f s\n", sc.name.c_str(), sc.time.duration,
                        s.steps, sc.time.step);
            std::printf("  static equilibrium (%d Newton iterations): wheel loads FL %.0f FR %.0f RL %.0f RR %.0f N\n",
                        e.iterations, e.wheel_loads[0], e.wheel_loads[1], e.wheel_loads[2], e.wheel_loads[3]);
            std::printf("  final: yaw %.4f deg, roll %.4f deg, pitch %.4f deg, lateral displacement %.4f m\n",
                        s.final_yaw * deg, s.final_roll * deg, s.final_pitch * deg, s.final_lateral);
            std::printf("  max |yaw| %.4f deg, max |roll| %.4f deg, max |lateral| %.4f m\n", s.max_abs_yaw * deg,
                        s.max_abs_roll * deg, s.max_abs_lateral);
            std::printf("  integrator: %s, %ld steps, %ld RHS evaluations; wall %.3f s (%.0fx real time, with output)\n",
                        s.stats.method.c_str(), s.stats.steps, s.stats.rhs_evaluations, s.wall_seconds,
                        s.wall_seconds > 0 ? sc.time.duration / s.wall_seconds : 0.0);
            std::printf("  wrote %s, %s%s%s\n", s.hdf5.string().c_str(), s.csv.string().c_str(),
                        s.png.empty() ? "" : ", ", s.png.string().c_str());
            return 0;
          }};
}

}  // namespace overtake::vehicle_io
