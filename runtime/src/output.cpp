#include "overtake/runtime/output.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "overtake/base/input_file.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/plot.hpp"
#include "overtake/io/text_file.hpp"
#include "overtake/rom_io/model_file.hpp"

namespace overtake::runtime {

namespace fs = std::filesystem;

rom::Model load_model(const fs::path& path, const std::string& option) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    std::string message = "the ROM file '" + path.string() + "' does not exist";
    if (path.lexically_normal() == fs::path(kDefaultModelPath).lexically_normal() || path.filename() == "default.h5")
      message += ". The default model ships in the repository as " + std::string(kDefaultModelPath) +
                 " (data/README.md): run from the repository root, or pass its path (or another model) with --rom FILE";
    throw base::InputError(path.string(), option, message);
  }
  try {
    return rom_io::read_model(path);
  } catch (const base::FileError& e) {
    throw base::InputError(path.string(), option, std::string("not a readable ROM file: ") + e.what());
  }
}

namespace {

std::string format_extremum(const char* what, const Extremum& e, double scale, const char* unit) {
  char buf[256];
  if (!std::isfinite(e.value))
    std::snprintf(buf, sizeof buf, "  %-28s -\n", what);
  else
    std::snprintf(buf, sizeof buf, "  %-28s %10.4g %-6s at t = %.3f s (%s)\n", what, e.value * scale, unit, e.time, e.car.c_str());
  return buf;
}

}  // namespace

std::string summary_text(const StudySummary& s) {
  const double deg = 180.0 / std::numbers::pi;
  std::string out;
  out += format_extremum("peak yaw angle", s.peak_yaw, deg, "deg");
  out += format_extremum("peak yaw rate", s.peak_yaw_rate, deg, "deg/s");
  out += format_extremum("peak lateral displacement", s.peak_lateral_displacement, 1.0, "m");
  out += format_extremum("min clearance between cars", s.min_clearance, 1.0, "m");
  out += format_extremum("min clearance to lane edges", s.min_edge_clearance, 1.0, "m");
  if (!std::isnan(s.contact_time)) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "warning: cars %s touch at t = %.3f s; %s\n", s.contact_cars.c_str(), s.contact_time,
                  s.ended_at_contact ? "the study ended there (there is no contact model)"
                                     : "there is no contact model: from there on the loads are not aerodynamics");
    out += buf;
  }
  if (!std::isnan(s.left_road_time)) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "warning: %s leaves the road (its footprint crosses the %s) at t = %.3f s\n",
                  s.left_road.substr(0, s.left_road.find(' ')).c_str(), s.left_road.substr(s.left_road.find(' ') + 1).c_str(),
                  s.left_road_time);
    out += buf;
  }
  for (const std::string& v : s.other_vehicles)
    out += "warning: not the vehicle the model was trained for (--allow-other-vehicle): " + v + "\n";
  if (s.coverage.available) {
    char buf[512];
    const auto& c = s.coverage;
    std::string error = "not recorded";
    if (!std::isnan(c.nearest_error[0])) {
      char e[128];
      std::snprintf(e, sizeof e, "drag %.1f %%, side force %.1f %%, yaw moment %.1f %%", 100.0 * c.nearest_error[0], 100.0 * c.nearest_error[1],
                    100.0 * c.nearest_error[2]);
      error = e;
    }
    std::snprintf(buf, sizeof buf, "  %s training run %s at %.3f (the campaign's spacing %.3f); its cross-validated error: %s\n",
                  c.covered ? "nearest" : "warning: outside the region the training campaign covers: nearest", s.coverage_nearest.c_str(),
                  c.distance, c.spacing, error.c_str());
    out += c.covered ? buf : buf + 2;
    if (!c.beyond_range.empty()) {
      out += "  beyond the training runs' range:";
      for (const std::string& b : c.beyond_range) out += " " + b;
      out += "\n";
    }
  }
  if (s.envelope.left()) {
    out += "warning: the run left the model's training envelope on " + std::to_string(s.envelope.steps_any_outside) + " of " +
           std::to_string(s.envelope.steps) + " steps (results there are extrapolated):\n";
    for (const std::string& line : s.envelope.describe()) out += "  " + line + "\n";
  }
  if (s.correction_envelope.left()) {
    out += "warning: the run left the envelope of the model's fidelity correction on " + std::to_string(s.correction_envelope.steps_any_outside) +
           " of " + std::to_string(s.correction_envelope.steps) + " steps (its correction is extrapolated there):\n";
    for (const std::string& line : s.correction_envelope.describe()) out += "  " + line + "\n";
  }
  return out;
}

std::vector<std::string> study_warnings(const StudySummary& s) {
  std::vector<std::string> w;
  for (const std::string& n : s.envelope.describe()) w.push_back("outside the model's training envelope: " + n);
  for (const std::string& n : s.correction_envelope.describe()) w.push_back("outside the envelope of the model's fidelity correction: " + n);
  for (const std::string& o : s.other_vehicles) w.push_back("another vehicle than the model's: " + o);
  if (s.coverage.available && !s.coverage.covered) w.push_back("outside the region the model's campaign covers (nearest run " + s.coverage_nearest + ")");
  if (!std::isnan(s.contact_time)) w.push_back("the cars touched at t = " + std::to_string(s.contact_time) + " s (" + s.contact_cars + "): the study ended there");
  if (!std::isnan(s.left_road_time)) w.push_back(s.left_road + " left the road at t = " + std::to_string(s.left_road_time) + " s");
  return w;
}

RunFiles write_run_outputs(const RomStudy& study, const fs::path& model_path, const fs::path& directory, bool plots) {
  fs::create_directories(directory);
  const base::Scenario& sc = study.scenario();
  const StudySummary s = study.summary();
  RunFiles files;
  files.hdf5 = directory / (sc.name + "_rom.h5");
  files.csv = directory / (sc.name + "_rom.csv");
  const std::size_t cols = study.columns().size();
  const long rows = study.has_series() ? study.steps_done() : 0;

  // HDF5: /series, /envelope, /summary; the effective scenario as /configuration.
  {
    io::h5::File f = io::h5::File::create(files.hdf5, {kRunSchema, kRunSchemaVersion, sc.effective_yaml});
    f.set_attribute("scenario", sc.name);
    f.set_attribute("coupling", base::to_string(sc.overtaking.coupling));
    f.set_attribute("model", model_path.string());
    f.set_attribute("model_fnv1a64", fs::exists(model_path) ? base::to_hex(base::fnv1a64_file(model_path)) : std::string());
    f.set_attribute("time_step", study.time_step());
    f.set_attribute("steps", static_cast<std::int64_t>(s.steps));
    {
      io::h5::TimeSeries ts = f.create_time_series("series", study.columns(), study.units());
      for (long n = 0; n < rows; ++n) ts.append(std::span<const double>(study.series_row(n), cols));
      ts.close();
    }
    {
    io::h5::Group env = f.create_group("envelope");
    std::vector<std::int64_t> counts;
    for (const auto& car : s.envelope.steps_outside)
      for (long c : car) counts.push_back(c);
    env.write("steps_outside", counts, "steps");
    env.set_attribute("shape", std::vector<std::string>{"cars", "features"}, "steps_outside");
    env.set_attribute("cars", s.envelope.cars);
    std::vector<std::string> features(base::kFeatureColumns.begin(), base::kFeatureColumns.end());
    env.set_attribute("features", features);
    env.set_attribute("steps_any_outside", static_cast<std::int64_t>(s.envelope.steps_any_outside));
    std::string warning;
    for (const std::string& line : s.envelope.describe()) warning += line + "\n";
    env.set_attribute("warning", s.envelope.left() ? "outside the training envelope: " + warning : std::string("inside"));
    if (!s.correction_envelope.cars.empty()) {
      std::string lines;
      for (const std::string& line : s.correction_envelope.describe()) lines += line + "\n";
      env.set_attribute("correction_steps_any_outside", static_cast<std::int64_t>(s.correction_envelope.steps_any_outside));
      env.set_attribute("correction_warning", s.correction_envelope.left() ? "outside the envelope of the fidelity correction: " + lines : std::string("inside"));
    }
    }
    {
    io::h5::Group sum = f.create_group("summary");
    auto put = [&](const std::string& key, const Extremum& e, const std::string& unit) {
      sum.set_attribute(key, e.value);
      sum.set_attribute(key + "_time", e.time);
      sum.set_attribute(key + "_where", e.car);
      sum.set_attribute(key + "_units", unit);
    };
    put("peak_yaw", s.peak_yaw, "rad");
    put("peak_yaw_rate", s.peak_yaw_rate, "rad/s");
    put("peak_lateral_displacement", s.peak_lateral_displacement, "m");
    put("min_clearance", s.min_clearance, "m");
    put("min_edge_clearance", s.min_edge_clearance, "m");
    sum.set_attribute("contact_time", s.contact_time);  // NaN: the cars never touched
    sum.set_attribute("contact_cars", s.contact_cars);
    sum.set_attribute("ended_at_contact", static_cast<std::int64_t>(s.ended_at_contact ? 1 : 0));
    sum.set_attribute("left_road_time", s.left_road_time);  // NaN: every car stayed on the road
    sum.set_attribute("left_road", s.left_road);
    // Cars run on a model trained for another body (--allow-other-vehicle): one line each, empty when none.
    std::string other;
    for (const std::string& v : s.other_vehicles) other += (other.empty() ? "" : "; ") + v;
    sum.set_attribute("other_vehicles", other);
    }
    f.commit();
  }
  // CSV: a header of names with their units, then the rows.
  {
    io::OutputFile file(files.csv);
    std::ostream& out = file.stream();
    for (std::size_t c = 0; c < cols; ++c) out << (c ? "," : "") << io::csv_header(study.columns()[c], study.units()[c]);
    out << '\n';
    // Each row formatted into one buffer by std::to_chars, which writes what printf's "%.10g" writes
    // (the same bytes) several times faster: formatting was most of a long study's command time.
    std::string line;
    char buf[32];
    for (long n = 0; n < rows; ++n) {
      const double* r = study.series_row(n);
      line.clear();
      for (std::size_t c = 0; c < cols; ++c) {
        if (c) line.push_back(',');
        const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, r[c], std::chars_format::general, 10);
        line.append(buf, ec == std::errc() ? end : buf);
      }
      line.push_back('\n');
      out.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
    file.commit();
  }
  if (plots && rows > 0) {
    const double deg = 180.0 / std::numbers::pi;
    const std::size_t xl_col = cols - 3;  // X_over_L, then the clearances (study.hpp)
    // As the full-order run's plots, from the end of the start-up load ramp on (unless that is all there is).
    const double from = study.series_row(rows - 1)[0] > 2.0 * base::kLoadRampSeconds ? base::kLoadRampSeconds : 0.0;
    char note[64] = "";
    if (from > 0.0) std::snprintf(note, sizeof note, ", from t = %.1f s (after the start-up load ramp)", from);
    io::Figure forces;
    forces.title = sc.name + ": aerodynamic loads from the ROM (" + base::to_string(sc.overtaking.coupling) + note + ")";
    io::Panel& pd = forces.add_panel("X/L [-]", "drag [N]");
    io::Panel& ps = forces.add_panel("X/L [-]", "side force Fy [N]");
    io::Panel& pm = forces.add_panel("X/L [-]", "yaw moment Mz [N m]");
    io::Figure motion;
    motion.title = sc.name + ": motion" + note;
    io::Panel& py = motion.add_panel("t [s]", "yaw angle [deg]");
    io::Panel& pr = motion.add_panel("t [s]", "yaw rate [deg/s]");
    io::Panel& pl = motion.add_panel("t [s]", "lateral displacement [m]");
    for (std::size_t i = 0; i < study.car_count(); ++i) {
      const std::size_t c0 = study.car_column(i);
      std::vector<double> t, xl, drag, side, mz, yaw, rate, lat;
      for (long n = 0; n < rows; ++n) {
        const double* r = study.series_row(n);
        if (r[0] < from) continue;
        t.push_back(r[0]);
        xl.push_back(r[xl_col]);
        drag.push_back(-r[c0 + kFx]);
        side.push_back(r[c0 + kFy]);
        mz.push_back(r[c0 + kMz]);
        yaw.push_back(r[c0 + kYaw] * deg);
        rate.push_back(r[c0 + kYawRate] * deg);
        lat.push_back(r[c0 + kLateral]);
      }
      const std::string name = base::car_label(sc.overtaking, i);
      pd.add_line(name, xl, drag);
      ps.add_line(name, xl, side);
      pm.add_line(name, xl, mz);
      py.add_line(name, t, yaw);
      pr.add_line(name, t, rate);
      pl.add_line(name, t, lat);
    }
    files.forces_png = directory / "forces_vs_XL.png";
    files.motion_png = directory / "motion.png";
    io::write_png(forces, files.forces_png);
    io::write_png(motion, files.motion_png);
  }
  return files;
}

}  // namespace overtake::runtime
