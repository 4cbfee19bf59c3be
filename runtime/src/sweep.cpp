#include "overtake/runtime/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <thread>

#include "overtake/base/error.hpp"
#include "overtake/io/plot.hpp"
#include "overtake/io/text_file.hpp"
#include <yaml-cpp/yaml.h>

namespace overtake::runtime {

namespace fs = std::filesystem;

SweepRow sweep_row(const StudySummary& s) {
  const double deg = 180.0 / std::numbers::pi;
  SweepRow r;
  r.min_clearance = s.min_clearance.value;
  r.peak_yaw_rate = s.peak_yaw_rate.value * deg;
  r.peak_yaw = s.peak_yaw.value * deg;
  r.peak_lateral_displacement = s.peak_lateral_displacement.value;
  r.min_edge_clearance = s.min_edge_clearance.value;
  r.envelope_steps_outside = s.envelope.steps_any_outside;
  r.contact_time = s.contact_time;
  r.left_road_time = s.left_road_time;
  return r;
}

namespace {

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

SweepRow run_one(const io::StudyRun& run, const std::vector<std::string>& keys, const rom::Model& model, SpecCache& specs) {
  SweepRow row;
  if (run.scenario) {
    try {
      StudyOptions o;
      o.record_series = false;
      o.specs = &specs;
      RomStudy study(*run.scenario, model, o);
      study.run();
      row = sweep_row(study.summary());
    } catch (const std::exception& e) {
      row.error = e.what();
    }
  } else {
    row.error = run.error;
  }
  row.name = run.name;
  for (const std::string& key : keys) {
    std::string value;
    for (const io::Override& o : run.overrides)
      if (o.path == key) value = scalar_text(o.value);
    row.varied.push_back(value);
  }
  return row;
}

}  // namespace

std::vector<SweepRow> run_sweep(const io::Study& study, const rom::Model& model, int threads) {
  const std::size_t n = study.runs.size();
  std::vector<SweepRow> rows(n);
  unsigned workers = threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
  workers = std::min<unsigned>(workers, static_cast<unsigned>(std::max<std::size_t>(n, 1)));
  SpecCache specs;
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) rows[i] = run_one(study.runs[i], study.grid_keys, model, specs);
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return rows;
}

double metric(const SweepRow& row, const std::string& name, const std::string& file) {
  if (name == "min_clearance") return row.min_clearance;
  if (name == "peak_yaw_rate") return row.peak_yaw_rate;
  if (name == "peak_yaw") return row.peak_yaw;
  if (name == "peak_lateral_displacement") return row.peak_lateral_displacement;
  if (name == "min_edge_clearance") return row.min_edge_clearance;
  throw base::InputError(file, "maps.metric",
                         "unknown metric '" + name +
                             "': use min_clearance, peak_yaw_rate, peak_yaw, peak_lateral_displacement or min_edge_clearance");
}

namespace {

const char* metric_label(const std::string& m) {
  if (m == "min_clearance") return "min clearance [m]";
  if (m == "peak_yaw_rate") return "peak yaw rate [deg/s]";
  if (m == "peak_yaw") return "peak yaw [deg]";
  if (m == "peak_lateral_displacement") return "peak lateral displacement [m]";
  return "min clearance to lane edges [m]";
}

}  // namespace

std::string key_label(const std::string& key) {
  // cars[i].<field>: the car by its number as the plots count them (car i + 1).
  std::string car, field = key;
  if (key.rfind("cars[", 0) == 0 && key.find("].") != std::string::npos) {
    const std::string index = key.substr(5, key.find("].") - 5);
    char* end = nullptr;
    const long i = std::strtol(index.c_str(), &end, 10);
    if (end != index.c_str() && *end == '\0') {
      car = "car " + std::to_string(i + 1) + "'s ";
      field = key.substr(key.find("].") + 2);
    }
  }
  static const std::vector<std::pair<std::string, std::string>> known = {
      {"wind.speed", "crosswind speed [m/s]"},
      {"wind.blows_toward_deg", "direction the wind blows toward [deg] (90: +y, to the left)"},
      {"gap", "lateral gap [m]"},
      {"speed", "speed [m/s]"},
      {"y", "initial lateral position [m]"},
      {"x_over_L", "initial X/L [-]"},
      {"driver.steering_wheel_angle_deg", "steering-wheel angle [deg]"},
      {"road.friction", "road friction [-]"},
  };
  for (const auto& [name, label] : known)
    if (field == name) return car + label + " (" + key + ")";
  return key;
}

namespace {

// Axis values of a varied key: numbers sorted ascending, or (non-numeric) in order of appearance.
std::vector<std::string> axis(const std::vector<SweepRow>& rows, std::size_t key, std::vector<double>& numeric) {
  std::vector<std::string> values;
  for (const SweepRow& r : rows)
    if (!r.varied[key].empty() && std::find(values.begin(), values.end(), r.varied[key]) == values.end()) values.push_back(r.varied[key]);
  bool all_numeric = true;
  std::vector<double> v;
  for (const std::string& s : values) {
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0') all_numeric = false;
    v.push_back(d);
  }
  if (all_numeric) {
    std::vector<std::size_t> order(values.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<std::string> sorted;
    numeric.clear();
    for (std::size_t i : order) {
      sorted.push_back(values[i]);
      numeric.push_back(v[i]);
    }
    return sorted;
  }
  numeric.clear();
  for (std::size_t i = 0; i < values.size(); ++i) numeric.push_back(static_cast<double>(i));
  return values;
}

}  // namespace

std::vector<std::pair<std::string, io::ColourMap>> risk_maps(const io::Study& study, const std::vector<SweepRow>& rows) {
  std::vector<std::pair<std::string, io::ColourMap>> out;
  for (const io::SweepMap& m : study.maps) {
    const auto kx = std::find(study.grid_keys.begin(), study.grid_keys.end(), m.x);
    const auto ky = std::find(study.grid_keys.begin(), study.grid_keys.end(), m.y);
    if (kx == study.grid_keys.end() || ky == study.grid_keys.end())
      throw base::InputError(study.source_file.string(), "maps", "a map's x and y must be grid keys: '" + m.x + "', '" + m.y + "'");
    const auto ix_key = static_cast<std::size_t>(kx - study.grid_keys.begin());
    const auto iy_key = static_cast<std::size_t>(ky - study.grid_keys.begin());
    io::ColourMap map;
    const std::vector<std::string> xs = axis(rows, ix_key, map.x), ys = axis(rows, iy_key, map.y);
    // A cell holds the worst run with its (x, y): the least clearance, the largest peak.
    const bool lower_is_worse = m.metric == "min_clearance" || m.metric == "min_edge_clearance";
    map.value.assign(xs.size() * ys.size(), std::numeric_limits<double>::quiet_NaN());
    map.mark.assign(xs.size() * ys.size(), io::kMarkNone);
    for (const SweepRow& r : rows) {
      if (!r.error.empty()) continue;
      const auto ix = static_cast<std::size_t>(std::find(xs.begin(), xs.end(), r.varied[ix_key]) - xs.begin());
      const auto iy = static_cast<std::size_t>(std::find(ys.begin(), ys.end(), r.varied[iy_key]) - ys.begin());
      if (ix >= xs.size() || iy >= ys.size()) continue;
      const double v = metric(r, m.metric, study.source_file.string());
      double& cell = map.value[iy * xs.size() + ix];
      if (std::isnan(cell) || (lower_is_worse ? v < cell : v > cell)) cell = v;
      // A cell is marked when any of its runs is (the runs of the other grid keys share it).
      std::uint8_t& mark = map.mark[iy * xs.size() + ix];
      if (r.envelope_steps_outside > 0) mark |= io::kMarkOutsideEnvelope;
      if (!std::isnan(r.contact_time)) mark |= io::kMarkContact;
      if (!std::isnan(r.left_road_time)) mark |= io::kMarkLeftRoad;
    }
    map.title = study.name + ": " + metric_label(m.metric);
    map.x_label = key_label(m.x);
    map.y_label = key_label(m.y);
    map.value_label = metric_label(m.metric);
    std::string file = study.name + "_" + m.metric + "_" + m.x + "_" + m.y + ".png";
    for (char& c : file)
      if (c == '[' || c == ']' || c == '/') c = '_';
    out.emplace_back(file, std::move(map));
  }
  return out;
}

SweepFiles write_sweep_outputs(const io::Study& study, const std::vector<SweepRow>& rows, const fs::path& directory) {
  fs::create_directories(directory);
  SweepFiles files;
  files.csv = directory / (study.name + "_results.csv");
  {
    io::OutputFile file(files.csv);
    std::ostream& out = file.stream();
    out << "run";
    for (const std::string& k : study.grid_keys) out << ',' << k;
    for (const auto& [name, unit] : {std::pair{"min_clearance", "m"}, std::pair{"peak_yaw_rate", "deg/s"}, std::pair{"peak_yaw", "deg"},
                                     std::pair{"peak_lateral_displacement", "m"}, std::pair{"min_edge_clearance", "m"},
                                     std::pair{"envelope_steps_outside", "steps"}, std::pair{"contact_time", "s"},
                                     std::pair{"left_road_time", "s"}})
      out << ',' << io::csv_header(name, unit);
    out << ",error\n";
    char buf[256];
    for (const SweepRow& r : rows) {
      out << r.name;
      for (const std::string& v : r.varied) out << ',' << v;
      if (r.error.empty()) {
        std::snprintf(buf, sizeof buf, ",%.10g,%.10g,%.10g,%.10g,%.10g,%ld,", r.min_clearance, r.peak_yaw_rate, r.peak_yaw,
                      r.peak_lateral_displacement, r.min_edge_clearance, r.envelope_steps_outside);
        out << buf;
        // Events: empty when they did not happen.
        for (const double t : {r.contact_time, r.left_road_time}) {
          if (!std::isnan(t)) {
            std::snprintf(buf, sizeof buf, "%.10g", t);
            out << buf;
          }
          out << ',';
        }
        out << '\n';
      } else {
        std::string e = r.error;
        std::replace(e.begin(), e.end(), '"', '\'');
        std::replace(e.begin(), e.end(), '\n', ' ');
        out << ",,,,,,,,,\"" << e << "\"\n";
      }
    }
    file.commit();
  }
  for (auto& [file, map] : risk_maps(study, rows)) {
    files.maps.push_back(directory / file);
    io::write_png(map, files.maps.back());
  }
  return files;
}

}  // namespace overtake::runtime
