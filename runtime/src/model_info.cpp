#include "overtake/runtime/model_info.hpp"

#include "overtake/base/scenario_inputs.hpp"
#include "overtake/rom/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/io/checkpoint_folder.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/rom/model.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/vehicle/spec.hpp"
#include "overtake/vehicle_io/spec_io.hpp"

namespace overtake::runtime {

namespace {

namespace fs = std::filesystem;

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, fmt, a, b, c, d);
  return text;
}

// One training run: what the model recorded, and what its dataset says where it still is.
std::string describe_source(const rom::SourceDataset& s) {
  std::string line = "  " + s.scenario + "  " + std::to_string(s.bytes) + " bytes, fnv1a64 " + base::to_hex(s.fnv1a64) + "\n    " + s.path;
  std::error_code ec;
  if (!fs::is_regular_file(s.path, ec)) return line + " (not at this path now)\n";
  if (fs::file_size(s.path, ec) != s.bytes) return line + " (there, but of another size: changed since training)\n";
  try {
    const io::SnapshotReader r(s.path);
    line += "\n    " + r.run().grid + " grid, " + std::to_string(r.run().dimension) + "D" + (r.run().dimension == 2 ? " plan view" : "") +
            ", " + r.run().coupling + ", " + std::to_string(r.steps()) + " steps of " + format("%g s", r.run().time_step) + ", status " +
            r.run().status;
  } catch (const std::exception& e) {
    line += " (there, but not readable: " + std::string(e.what()) + ")";
  }
  return line + "\n";
}

std::string describe_car(const rom::CarModel& c, std::size_t slot) {
  std::ostringstream out;
  out << "car slot " << slot << " '" << c.name << "'\n"
      << "  trained for: frontal area " << format("%.4g", c.frontal_area) << " m^2, wheelbase " << format("%.4g", c.wheelbase)
      << " m (the coefficients' reference area and length)"
      << (c.length > 0.0 ? format(", body %.4g x %.4g x %.4g m (length x width x height)", c.length, c.width, c.height)
                         : std::string(", body dimensions not recorded"))
      << (c.outline_fnv1a64.empty() ? std::string() : ", plan-view outline fnv1a64 " + c.outline_fnv1a64)
      << (c.surface_fnv1a64.empty() ? std::string() : ", surface fnv1a64 " + c.surface_fnv1a64)
      << "\n"
      << "  training envelope (every input the model reads; outside it the model extrapolates):\n";
  for (std::size_t k = 0; k < base::kFeatureCount; ++k) {
    const std::string unit = base::kFeatureUnits[k];
    out << "    " << base::kFeatureColumns[k] << " [" << unit << "]: " << format("%.4g .. %.4g", c.envelope.min[k], c.envelope.max[k]);
    if (unit == "rad") out << format("  (%.3g .. %.3g deg)", c.envelope.min[k] * 180.0 / std::numbers::pi, c.envelope.max[k] * 180.0 / std::numbers::pi);
    out << "\n";
  }
  if (!c.correction.empty()) {
    static constexpr std::array<const char*, 6> kCoefficients = {"C_D", "C_S", "C_L", "C_Mx", "C_My", "C_Mz"};
    out << "  fidelity correction C = rho C_base + Q(f; d), rho per coefficient:";
    for (std::size_t k = 0; k < 6; ++k) out << " " << kCoefficients[k] << " " << format("%.3f", c.correction.scale(static_cast<Eigen::Index>(k)));
    out << "\n  envelope of the runs the correction was fitted on (outside it the correction extrapolates):\n";
    for (std::size_t k = 0; k < base::kFeatureCount; ++k)
      out << "    " << base::kFeatureColumns[k] << " [" << base::kFeatureUnits[k] << "]: "
          << format("%.4g .. %.4g", c.correction.envelope.min[k], c.correction.envelope.max[k]) << "\n";
  }
  out << "  POD: field " << c.field_amplitude_map.rows() << " modes of " << c.field_dofs << " dofs, energy " << format("%.6f", c.field_energy)
      << "; surface " << c.surface_amplitude_map.rows() << " modes of " << c.surface_dofs << " stations, energy "
      << format("%.6f", c.surface_energy) << "\n";
  const rom::RemainderLibrary& l = c.library;
  if (l.runs.empty()) {
    out << "  remainder: " << (c.A.size() > 0 && c.A.norm() > 0.0 ? "DMDc" : "none (the quasi-steady map alone)") << "\n";
    return out.str();
  }
  out << "  remainder library: " << l.runs.size() << " runs over X/L " << format("%.2f .. %.2f", l.x0, l.x0 + static_cast<double>(l.points - 1) * l.dx)
      << ", reach R = " << format("%.2f", l.reach) << ", drift scale " << format("%.2f", l.drift_scale) << " m\n";
  if (l.reach_scores.rows() > 0) {
    out << "  leave-one-run-out error of the library (RMS / range of C_D, C_S, C_Mz, -2 <= X/L <= 2):";
    for (Eigen::Index i = 0; i < l.reach_scores.rows(); ++i)
      out << format(" R %.2f: %.4f", l.reach_scores(i, 0), l.reach_scores(i, 1)) << (i + 1 < l.reach_scores.rows() ? "," : "");
    out << "\n";
  }
  return out.str();
}

// A table row of text cells, as printf formats them.
template <typename... Cells>
std::string text_row(const char* f, Cells... cells) {
  char b[512];
  std::snprintf(b, sizeof b, f, cells...);
  return b;
}

// The held-out verification recorded in the model: per run and car the RMS errors of the ROM and
// the quasi-steady baseline, the peak motion errors, and per load the worst and the median run.
std::string describe_held_out(const rom::Model& m, const fs::path& file) {
  const rom::HeldOutVerification& v = m.held_out;
  std::ostringstream out;
  if (v.empty()) {
    out << "held-out verification: none recorded (`overtake verify --campaign HELDOUT.yaml --rom " << file.string()
        << " --fom-dir DIR --record` records it)\n";
    return out.str();
  }
  std::size_t passed = 0, inside = 0;
  for (const auto& r : v.runs) {
    passed += r.passed ? 1 : 0;
    inside += r.inside_envelope ? 1 : 0;
  }
  out << "held-out verification: campaign " << v.campaign << ", " << v.runs.size() << (v.runs.size() == 1 ? " run" : " runs")
      << " the model was not trained on, scored by overtake "
      << v.build_version << " at " << v.recorded_utc << "\n"
      << "  RMS error over the full-order peak-to-peak, " << format("%g <= X/L <= %g", v.window_min, v.window_max) << ", "
      << format("%g Hz", v.lowpass_hz) << " low-pass; thresholds drag " << format("%.0f %%", 100 * v.thresholds[0]) << ", side force "
      << format("%.0f %%", 100 * v.thresholds[1]) << ", yaw moment " << format("%.0f %%", 100 * v.thresholds[2]) << "; QS: the quasi-steady baseline\n"
      << "  " << passed << " of " << v.runs.size() << " pass every verify score, " << inside << " inside the training envelope\n";
  out << text_row("    %-24s %-6s %7s %7s %7s | %7s %7s %7s | %8s %8s  %s\n", "run", "car", "drag", "side", "yaw mom", "QS drag", "QS side", "QS yaw",
                "peak yaw", "peak lat", "verdict");
  const auto pct = [](double x) { return std::isnan(x) ? std::string("-") : format("%.1f %%", 100 * x); };
  const auto signed_pct = [](double x) { return std::isnan(x) ? std::string("-") : format("%+.1f %%", 100 * x); };
  for (const auto& r : v.runs)
    for (std::size_t c = 0; c < r.cars.size(); ++c) {
      const auto& x = r.cars[c];
      out << text_row("    %-24s %-6s %7s %7s %7s | %7s %7s %7s | %8s %8s  %s\n", c == 0 ? r.name.c_str() : "",
                    c < m.cars.size() ? m.cars[c].name.c_str() : "?", pct(x[0]).c_str(), pct(x[1]).c_str(), pct(x[2]).c_str(), pct(x[3]).c_str(),
                    pct(x[4]).c_str(), pct(x[5]).c_str(), signed_pct(x[6]).c_str(), signed_pct(x[7]).c_str(),
                    c == 0 ? (std::string(r.passed ? "pass" : "FAIL") + (r.inside_envelope ? "" : ", outside the envelope")).c_str() : "");
    }
  // Per load over every run and car: the median and the worst, the ROM beside the baseline.
  static constexpr std::array<const char*, 3> kLoads = {"drag", "side force", "yaw moment"};
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<double> rom, qs;
    for (const auto& r : v.runs)
      for (const auto& x : r.cars) {
        if (!std::isnan(x[k])) rom.push_back(x[k]);
        if (!std::isnan(x[k + 3])) qs.push_back(x[k + 3]);
      }
    const auto median = [](std::vector<double> a) {
      if (a.empty()) return std::nan("");
      std::sort(a.begin(), a.end());
      return a.size() % 2 ? a[a.size() / 2] : 0.5 * (a[a.size() / 2 - 1] + a[a.size() / 2]);
    };
    const auto worst = [](const std::vector<double>& a) { return a.empty() ? std::nan("") : *std::max_element(a.begin(), a.end()); };
    out << "  " << kLoads[k] << ": median " << pct(median(rom)) << ", worst " << pct(worst(rom)) << " (quasi-steady: median " << pct(median(qs))
        << ", worst " << pct(worst(qs)) << ")\n";
  }
  return out.str();
}

}  // namespace

std::string describe_model(const fs::path& file) {
  const rom::Model m = rom_io::read_model(file);  // checks the schema and every array
  const io::h5::File f = io::h5::File::open_any(file);
  std::ostringstream out;
  out << "model " << file.string() << "\n"
      << "  " << fs::file_size(file) << " bytes, fnv1a64 " << base::to_hex(base::fnv1a64_file(file)) << ", schema " << f.schema() << " v"
      << f.schema_version() << "\n"
      << "  trained by overtake " << m.trained_build_version << " at " << m.trained_utc
      << (f.attribute_string("created_utc") != m.trained_utc ? ", file written at " + f.attribute_string("created_utc") : std::string()) << "\n"
      << "  fidelity: " << m.fidelity
      << (m.corrected() ? " (its map and remainder from " + std::to_string(m.sources.size()) + " " + m.base_fidelity + " runs, corrected to " +
                              m.fidelity + " by " + std::to_string(m.correction_sources.size()) + " " + m.fidelity + " runs)"
          : m.fidelity == "plan-view-2d" ? std::string(" (trained on the 2D plan view, its loads scaled to 3D)")
                                          : std::string())
      << "\n"
      << "  integrity: "
      << (f.schema_version() >= 3 ? std::string("every array checked against its Fletcher-32 checksum") +
                                        (m.modes_fnv1a64 ? ", modes file " + rom_io::modes_path_for(file).filename().string() +
                                                               " checked against fnv1a64 " + base::to_hex(m.modes_fnv1a64)
                                                         : std::string(", no modes file recorded"))
                                  : std::string("no checksums (an older schema version: `overtake model upgrade` adds them)"))
      << "\n"
      << "  exchange step " << format("%g", m.time_step) << " s (studies must use it), X/L measured in L = " << format("%g", m.reference_length)
      << " m\n"
      << m.cars.size() << " car slots (a scenario's cars take them by index)\n";
  for (std::size_t i = 0; i < m.cars.size(); ++i) out << describe_car(m.cars[i], i);
  out << "training runs (" << m.sources.size() << "):\n";
  for (const rom::SourceDataset& s : m.sources) out << describe_source(s);
  if (m.corrected()) {
    out << "runs of the fidelity correction (" << m.correction_sources.size() << "):\n";
    for (const rom::SourceDataset& s : m.correction_sources) {
      out << describe_source(s);
      if (s.cross_validation_error.size() == 6 * m.cars.size()) {
        out << "      leave-one-run-out RMS error of the corrected model / the run's range, per car C_D C_S C_L C_Mx C_My C_Mz:";
        for (std::size_t k = 0; k < s.cross_validation_error.size(); ++k) out << (k % 6 == 0 ? "  " : " ") << format("%.1f %%", 100 * s.cross_validation_error[k]);
        out << "\n";
      }
    }
  }
  // The region the campaign covers (rom/coverage.hpp): each run's scenario inputs and its
  // cross-validated errors, and the campaign's spacing in them.
  const rom::CampaignSpace space = rom::campaign_space(m);
  if (!space.runs.empty()) {
    out << "campaign coverage: scenario inputs of each run, scaled distances in the runs' ranges; spacing (median distance to the "
           "nearest run) "
        << format("%.3f", space.spacing()) << "; a scenario farther than " << format("%.1f", rom::kCoverageFactor)
        << " spacings from every run, or beyond a range by a tenth of it, is outside the covered region\n    ";
    for (std::size_t k = 0; k < base::kScenarioInputs; ++k)
      out << base::kScenarioInputNames[k] << " [" << base::kScenarioInputUnits[k] << "]" << (k + 1 < base::kScenarioInputs ? ", " : "");
    out << "; cross-validated error (largest over the cars) drag / side / yaw moment\n";
    for (std::size_t i = 0; i < m.sources.size(); ++i) {
      out << "    " << m.sources[i].scenario << ":";
      for (double v : space.runs[i]) out << " " << (std::isnan(v) ? std::string("-") : format("%.4g", v));
      const rom::Coverage own = rom::coverage(m, space.runs[i]);
      if (!std::isnan(own.nearest_error[0]))
        out << format("   %.1f / %.1f / %.1f %%", 100 * own.nearest_error[0], 100 * own.nearest_error[1], 100 * own.nearest_error[2]);
      out << "\n";
    }
  }
  out << "training settings:\n";
  std::istringstream settings(m.settings);
  for (std::string line; std::getline(settings, line);) out << "  " << line << "\n";
  fs::path report = file;
  report.replace_extension();
  report = fs::path(report.string() + "_report") / "report.md";
  std::error_code ec;
  out << "cross-validation and the training report: "
      << (fs::is_regular_file(report, ec) ? report.string() : "no report beside the model (`overtake train` writes it)") << "\n"
      << describe_held_out(m, file);
  return out.str();
}

void upgrade_model(const std::filesystem::path& from, const std::filesystem::path& to, const std::filesystem::path& vehicle) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(to, ec) || fs::exists(rom_io::modes_path_for(to), ec))
    throw base::InputError("command line", "--out", to.string() + " or its modes file exists: upgrade into a new file");
  rom::Model model = rom_io::read_model(from);
  if (!vehicle.empty()) {  // the body the model was trained for, for the runtime to compare
    const vehicle::VehicleSpec spec = vehicle_io::load_vehicle_spec(vehicle);
    for (rom::CarModel& m : model.cars) {
      if (std::fabs(spec.body.frontal_area - m.frontal_area) > 0.01 * m.frontal_area ||
          std::fabs(spec.body.wheelbase - m.wheelbase) > 0.01 * m.wheelbase)
        throw base::InputError(vehicle.string(), "body",
                               "frontal area " + format("%.4g m^2", spec.body.frontal_area) + " and wheelbase " +
                                   format("%.4g m", spec.body.wheelbase) + " are not those car slot '" + m.name + "' was trained for (" +
                                   format("%.4g m^2, %.4g m", m.frontal_area, m.wheelbase) + "): not the vehicle of this model");
      m.length = spec.body.length;
      m.width = spec.body.width;
      m.height = spec.body.height;
      if (!spec.body.outline_file.empty())
        m.outline_fnv1a64 = base::file_fingerprint(spec.body.outline_file);
      if (!spec.body.surface_file.empty()) m.surface_fnv1a64 = base::file_fingerprint(spec.body.surface_file);
    }
  }
  const std::vector<rom_io::CarModes> modes = rom_io::read_modes(rom_io::modes_path_for(from));
  rom_io::write_modes(modes, rom_io::modes_path_for(to), model.settings);
  model.modes_fnv1a64 = base::fnv1a64_file(rom_io::modes_path_for(to));
  try {
    rom_io::write_model(model, to);
  } catch (...) {
    fs::remove(rom_io::modes_path_for(to), ec);
    throw;
  }
}

io::Command add_model_command(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("model", "What a reduced-order model file holds: `overtake model info MODEL.h5`");
  cmd->require_subcommand(1);
  auto* info = cmd->add_subcommand("info",
                                   "Its checksum and version, the training runs and settings, the body and training envelope of every "
                                   "car slot, the remainder library's cross-validation and where the training report is");
  auto file = std::make_shared<std::string>();
  info->add_option("model", *file, "Model file (HDF5, written by overtake train)")->required()->check(CLI::ExistingFile);
  auto* upgrade = cmd->add_subcommand("upgrade",
                                      "Rewrite a model of an older schema version, and its modes file, in the current one (array "
                                      "checksums, the modes file's checksum), value for value");
  auto from = std::make_shared<std::string>();
  auto to = std::make_shared<std::string>();
  auto vehicle = std::make_shared<std::string>();
  upgrade->add_option("model", *from, "Model file of an older version")->required()->check(CLI::ExistingFile);
  upgrade->add_option("--out", *to, "New model file (its modes file goes beside it); never the old one")->required();
  upgrade->add_option("--vehicle", *vehicle,
                      "The vehicle spec the model was trained for (its frontal area and wheelbase must match): its length, width "
                      "and height are recorded, and the runtime then refuses another body")
      ->check(CLI::ExistingFile);
  return {cmd, [info, file, upgrade, from, to, vehicle]() -> int {
            if (info->parsed()) {
              std::fputs(describe_model(*file).c_str(), stdout);
              return 0;
            }
            (void)upgrade;
            upgrade_model(*from, *to, *vehicle);
            std::printf("%s (modes %s): schema '%s' version %d\n", to->c_str(), rom_io::modes_path_for(*to).string().c_str(),
                        rom_io::kModelSchema, rom_io::kModelSchemaVersion);
            return 0;
          }};
}

}  // namespace overtake::runtime
