#include "overtake/io/command.hpp"

#include <cmath>
#include <iostream>
#include <numbers>

#include "overtake/base/error.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/base/wind.hpp"

namespace overtake::io {

void add_common_overrides(CLI::App& command, CommonOverrides& o, bool with_grid) {
  if (with_grid)
    command.add_option("--grid", o.grid, "Grid preset, overrides cfd.grid")->check(CLI::IsMember({"coarse", "medium", "default", "fine"}));
  command.add_option("--duration", o.duration, "Simulated time [s], overrides time.duration")->check(CLI::PositiveNumber);
  command.add_option("--out", o.out, "Output folder, overrides output.directory");
  command.add_option("--set", o.set, "Override any scenario key: key.path=value (repeatable), e.g. --set wind.speed=12");
}

std::vector<Override> to_overrides(const CommonOverrides& o) {
  std::vector<Override> out;
  if (!o.grid.empty()) out.push_back({"cfd.grid", YAML::Node(o.grid), "command line --grid"});
  if (o.duration) out.push_back({"time.duration", YAML::Node(*o.duration), "command line --duration"});
  if (!o.out.empty()) out.push_back({"output.directory", YAML::Node(o.out), "command line --out"});
  for (const std::string& s : o.set) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw base::InputError("command line --set", s, "expected key.path=value, e.g. wind.speed=12");
    YAML::Node value;
    try {
      value = YAML::Load(s.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw base::InputError("command line --set", s, "the value is not valid YAML: " + e.msg);
    }
    out.push_back({s.substr(0, eq), value, "command line --set " + s});
  }
  return out;
}

void add_progress_option(CLI::App& command, ProgressStyle& style) {
  const std::map<std::string, ProgressStyle> names{{"bar", ProgressStyle::bar}, {"json", ProgressStyle::json}, {"none", ProgressStyle::none}};
  command.add_option("--progress", style, "Progress on stderr: bar, json (one line per second) or none")
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case));
}

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

void print_overtaking_summary(const base::Scenario& sc) {
  const base::OvertakingOptions& ot = sc.overtaking;
  const base::CrosswindField wind(ot.wind);
  std::vector<base::CarPlanarState> states;
  for (const base::CarOptions& c : ot.cars) states.push_back(base::initial_planar_state(c));
  const double L = ot.cars.front().body.length;
  std::printf("# initial state (ground frame, reference points; docs/conventions.md)\n");
  std::printf("# %-12s %9s %8s %8s %7s %8s %9s %9s %8s %10s\n", "car", "x[m]", "y[m]", "X/L", "gap[m]", "V[m/s]",
              "Vapp[m/s]", "beta[deg]", "q[Pa]", "Re_L");
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Eigen::Vector2d w = wind.velocity(states[i].x, states[i].y, 0.0);
    const base::CarFeatures f = base::car_features(states, i, w, sc.air.density, L);
    std::printf("# %-12s %9.3f %8.3f %8.3f %7.3f %8.2f %9.2f %9.2f %8.1f %10.4g\n", ot.cars[i].name.c_str(), states[i].x,
                states[i].y, base::x_over_L(states.front(), states[i], L), f.has_partner ? f.lateral_gap : 0.0, ot.cars[i].speed,
                f.apparent_speed, f.apparent_yaw * kRadToDeg, f.dynamic_pressure,
                f.apparent_speed * L / sc.air.kinematic_viscosity);
  }
  if (states.size() >= 2) {
    const double closing = ot.cars[1].speed - ot.cars[0].speed;
    const double xl_end = ot.cars[1].x_over_L + closing * sc.time.duration / L;
    std::printf("# X/L of %s relative to %s at the end (straight paths): %.3f\n", ot.cars[1].name.c_str(),
                ot.cars[0].name.c_str(), xl_end);
  }
  std::printf("# steps: %.0f of %.4g s\n", std::round(sc.time.duration / sc.time.step), sc.time.step);
}

}  // namespace

Command add_check_command(CLI::App& parent, std::function<void(const base::Scenario&)> deep_check) {
  auto* cmd = parent.add_subcommand("check", "Validate a scenario, campaign or sweep file and print the effective configuration");
  auto file = std::make_shared<std::string>();
  auto common = std::make_shared<CommonOverrides>();
  cmd->add_option("file", *file, "Scenario, campaign or sweep YAML file")->required();
  add_common_overrides(*cmd, *common);
  Command c;
  c.app = cmd;
  c.run = [file, common, deep_check]() -> int {
    const std::string kind = peek_kind(*file);
    if (kind == "design")
      throw base::InputError(*file, "kind", "a design file: `overtake campaign design " + *file +
                                                " --out CAMPAIGN.yaml` checks it and writes its campaign, which `overtake check` checks");
    if (kind == "campaign" || kind == "sweep") {
      const Study st = load_study(*file, to_overrides(*common));
      std::cout << st.effective_yaml;
      int bad = 0;
      std::printf("# %zu runs from base %s\n", st.runs.size(), st.base_file.c_str());
      for (const StudyRun& r : st.runs) {
        std::string error = r.error;
        if (r.scenario && deep_check) {
          try {
            deep_check(*r.scenario);
          } catch (const std::exception& e) {
            error = "run '" + r.name + "': " + e.what();
          }
        }
        if (r.scenario && error.empty()) {
          std::printf("#   ok   %s\n", r.name.c_str());
        } else {
          std::printf("#   BAD  %s\n", error.c_str());
          ++bad;
        }
      }
      if (bad) {
        std::fprintf(stderr, "overtake check: %d of %zu runs have invalid scenarios\n", bad, st.runs.size());
        return base::to_int(base::ExitCode::bad_input);
      }
      return 0;
    }
    const base::Scenario sc = load_scenario(*file, to_overrides(*common));
    if (deep_check) deep_check(sc);
    std::cout << "# effective configuration of " << *file << " (every value used, defaults included)\n";
    std::cout << sc.effective_yaml;
    if (sc.kind == base::ScenarioKind::overtaking) print_overtaking_summary(sc);
    std::printf("# %s: valid %s scenario\n", file->c_str(), base::to_string(sc.kind).c_str());
    return 0;
  };
  return c;
}

}  // namespace overtake::io
