#include "overtake/design/design_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "overtake/base/error.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/text_file.hpp"
#include "overtake/io/yaml_reader.hpp"

namespace overtake::design {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxRuns = 10000;
constexpr const char* kClosingSpeed = "closing_speed";
constexpr const char* kGustAt = "gust_at_x_over_L";

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// A design value rounded for the campaign file: 4 decimals (mm, mm/s, 1e-4 deg).
double rounded(double v) { return std::round(v * 1e4) / 1e4; }


/// The run's overrides: its design values (closing_speed turned into cars[1].speed).
std::vector<std::pair<std::string, YAML::Node>> run_values(const std::vector<DesignKey>& keys, const std::vector<double>& u,
                                                           double car0_speed_default) {
  std::vector<std::pair<std::string, YAML::Node>> out;
  double car0_speed = car0_speed_default;
  std::optional<double> closing;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const DesignKey& key = keys[k];
    if (!key.values.empty()) {
      const auto n = key.values.size();
      const auto i = std::min(n - 1, static_cast<std::size_t>(u[k] * static_cast<double>(n)));
      out.emplace_back(key.path, YAML::Load(key.values[i]));
      continue;
    }
    const double v = rounded(key.lo + u[k] * (key.hi - key.lo));
    if (key.path == kClosingSpeed) {
      closing = v;
      continue;
    }
    if (key.path == kGustAt) continue;  // turned into wind.profile.start once the run's speeds are known
    if (key.path == "cars[0].speed") car0_speed = v;
    out.emplace_back(key.path, io::number_node(v));
  }
  if (closing) out.emplace_back("cars[1].speed", io::number_node(rounded(car0_speed + *closing)));
  return out;
}

}  // namespace

void write_campaign_file(const fs::path& campaign_file, const std::string& text, bool overwrite) {
  if (fs::exists(campaign_file) && !overwrite)
    throw base::InputError(campaign_file.string(), "", "the campaign file exists: give --overwrite to replace it");
  const fs::path temporary = io::temporary_path_for(campaign_file);
  io::write_text_file(temporary, text);
  try {
    (void)io::load_study(temporary);
  } catch (...) {
    std::error_code ec;
    fs::remove(temporary, ec);
    throw;
  }
  io::commit_temporary(temporary, campaign_file);
}

DesignResult write_campaign_design(const fs::path& design_file, const fs::path& campaign_file, bool overwrite) {
  io::YamlDocument doc = io::YamlDocument::load(design_file);
  const YAML::Node node = doc.fresh_copy();
  io::Section root = doc.root();
  const std::string file = design_file.string();
  std::string kind, name;
  root.required("kind", kind);
  if (kind != "design") root.fail("kind", "expected 'design', got '" + kind + "'");
  root.required("name", name);
  fs::path base;
  root.required_path("base", base);
  int runs = 0, candidates = 200, parallel = 1;
  std::uint64_t seed = 1;
  root.required("runs", runs, io::Range::closed(2, kMaxRuns));
  root.optional("seed", seed);
  root.optional("candidates", candidates, io::Range::closed(1, 100000));
  root.optional("parallel", parallel, io::Range::closed(0, 256));
  std::optional<double> to_x_over_L;
  if (auto d = root.child_optional("duration")) {
    double x = 0.0;
    d->required("to_x_over_L", x, io::Range::closed(-100.0, 100.0));
    d->finish();
    to_x_over_L = x;
  }
  if (root.has("set")) root.child("set");
  // extra_runs: checked as a campaign's runs when the campaign is read back below.
  if (root.has("extra_runs")) (void)root.list("extra_runs", false);

  // The keys, in file order.
  DesignResult r;
  r.runs = runs;
  if (!root.has("keys")) root.fail("keys", "missing required key; expected the design keys, each a range [lo, hi] or {values: [...]}");
  (void)root.child("keys");
  const YAML::Node keys = node["keys"];
  std::set<std::string> seen;
  for (auto it = keys.begin(); it != keys.end(); ++it) {
    DesignKey key;
    key.path = it->first.as<std::string>();
    const std::string where = "keys." + key.path;
    if (!seen.insert(key.path).second) throw base::InputError(file, where, "key given twice");
    const YAML::Node v = it->second;
    if (v.IsSequence()) {
      if (v.size() != 2) throw base::InputError(file, where, "expected a range [lo, hi] of two numbers");
      try {
        key.lo = v[0].as<double>();
        key.hi = v[1].as<double>();
      } catch (const YAML::Exception&) {
        throw base::InputError(file, where, "expected a range [lo, hi] of two numbers");
      }
      if (!(std::isfinite(key.lo) && std::isfinite(key.hi) && key.hi > key.lo))
        throw base::InputError(file, where, "expected a range [lo, hi] with lo < hi, got [" + number_text(key.lo) + ", " + number_text(key.hi) + "]");
    } else if (v.IsMap() && v["values"] && v.size() == 1 && v["values"].IsSequence() && v["values"].size() >= 2) {
      for (std::size_t i = 0; i < v["values"].size(); ++i) {
        YAML::Emitter e;
        e << YAML::Flow << v["values"][i];
        key.values.push_back(e.c_str());
      }
    } else {
      throw base::InputError(file, where, "expected a range [lo, hi] or a choice {values: [a, b, ...]} of at least two values");
    }
    if (key.path == kGustAt && !key.values.empty())
      throw base::InputError(file, where, "gust_at_x_over_L takes a range [lo, hi] of car 2's X/L relative to car 1");
    if (key.path == kClosingSpeed && !key.values.empty())
      throw base::InputError(file, where, "closing_speed takes a range [lo, hi] [m/s]");
    if (key.path == kClosingSpeed && !(key.lo > 0.0))
      throw base::InputError(file, where, "expected a closing speed range above 0 m/s (car 2 overtakes car 1)");
    r.keys.push_back(key);
  }
  if (r.keys.empty()) throw base::InputError(file, "keys", "expected at least one design key");
  for (const DesignKey& k : r.keys)
    if (k.path == "cars[1].speed" && seen.count(kClosingSpeed))
      throw base::InputError(file, "keys.cars[1].speed", "give car 2's speed either as cars[1].speed or as closing_speed, not both");
  root.finish();

  // The design, and how it fills the cube against random draws of the same size.
  const int d = static_cast<int>(r.keys.size());
  r.unit = maximin_latin_hypercube(runs, d, seed, candidates);
  r.min_distance = min_distance(r.unit);
  r.discrepancy = centred_l2_discrepancy(r.unit);
  for (int k = 0; k < 20; ++k) {
    const Points random = uniform_random(runs, d, seed + 1000 + static_cast<std::uint64_t>(k));
    r.random_min_distance += min_distance(random) / 20.0;
    r.random_discrepancy += centred_l2_discrepancy(random) / 20.0;
  }

  // The campaign: common set, then the runs, each checked as a scenario.
  std::vector<io::Override> common;
  if (node["set"])
    for (auto it = node["set"].begin(); it != node["set"].end(); ++it)
      common.push_back({it->first.as<std::string>(), it->second, file + ": set." + it->first.as<std::string>()});
  const base::Scenario base_scenario = io::load_scenario(base, common);
  if (base_scenario.kind != base::ScenarioKind::overtaking)
    throw base::InputError(file, "base", "a design needs an overtaking base scenario, got kind '" + base::to_string(base_scenario.kind) + "'");
  const double car0_speed = base_scenario.overtaking.cars.front().speed;

  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "kind" << YAML::Value << "campaign";
  out << YAML::Key << "name" << YAML::Value << name;
  const fs::path out_dir = fs::absolute(campaign_file).parent_path();
  out << YAML::Key << "base" << YAML::Value << fs::relative(fs::absolute(base), out_dir).generic_string();
  out << YAML::Key << "parallel" << YAML::Value << parallel;
  if (node["set"]) out << YAML::Key << "set" << YAML::Value << node["set"];
  out << YAML::Key << "runs" << YAML::Value << YAML::BeginSeq;
  for (int i = 0; i < runs; ++i) {
    char run_name[64];
    std::snprintf(run_name, sizeof run_name, "_d%03d", i + 1);
    const std::string run = name + run_name;
    std::vector<std::pair<std::string, YAML::Node>> values = run_values(r.keys, r.unit[static_cast<std::size_t>(i)], car0_speed);
    std::vector<io::Override> overrides = common;
    for (const auto& [k, v] : values) overrides.push_back({k, v, file + ": run " + run + ", " + k});
    base::Scenario sc;
    auto load = [&] {
      try {
        sc = io::load_scenario(base, overrides);
      } catch (const base::InputError& e) {
        throw base::InputError(file, "keys", "design run " + run + " is not a valid scenario: " + e.what());
      }
    };
    load();
    // The gust's start from the X/L at which it should come: the relative position moves at the
    // closing speed over car 1's length.
    for (std::size_t k = 0; k < r.keys.size(); ++k) {
      if (r.keys[k].path != kGustAt) continue;
      const auto& cars = sc.overtaking.cars;
      const double at = rounded(r.keys[k].lo + r.unit[static_cast<std::size_t>(i)][k] * (r.keys[k].hi - r.keys[k].lo));
      const double closing = cars.size() >= 2 ? cars[1].speed - cars[0].speed : 0.0;
      if (!(closing > 0.0) || sc.overtaking.wind.temporal != base::WindTemporal::one_minus_cosine)
        throw base::InputError(file, "keys.gust_at_x_over_L", "needs a closing car 2 (closing_speed) and a one-minus-cosine wind.profile in set");
      const double start = (at - cars[1].x_over_L) * cars[0].body.length / closing;
      if (!(start >= 0.0))
        throw base::InputError(file, "keys.gust_at_x_over_L", "design run " + run + ": X/L " + number_text(at) + " is behind car 2's start " +
                                                                  number_text(cars[1].x_over_L));
      values.emplace_back("wind.profile.start", io::number_node(std::round(start * 1000.0) / 1000.0));
      overrides.push_back({"wind.profile.start", values.back().second, file + ": run " + run + ", gust_at_x_over_L"});
      load();
    }
    if (to_x_over_L) {
      const auto& cars = sc.overtaking.cars;
      if (cars.size() < 2) throw base::InputError(file, "duration", "to_x_over_L needs two cars");
      const double closing = cars[1].speed - cars[0].speed;
      if (!(closing > 0.0))
        throw base::InputError(file, "duration", "design run " + run + ": car 2 (" + number_text(cars[1].speed) + " m/s) does not close on car 1 (" +
                                                     number_text(cars[0].speed) + " m/s); use closing_speed");
      const double span = (*to_x_over_L - cars[1].x_over_L) * cars[0].body.length;
      if (!(span > 0.0)) throw base::InputError(file, "duration.to_x_over_L", "expected an X/L beyond car 2's start " + number_text(cars[1].x_over_L));
      values.emplace_back("time.duration", io::number_node(std::ceil(span / closing * 100.0) / 100.0));
    }
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << run << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : values) out << YAML::Key << k << YAML::Value << v;
    out << YAML::EndMap << YAML::EndMap;
  }
  if (node["extra_runs"])
    for (std::size_t i = 0; i < node["extra_runs"].size(); ++i) out << node["extra_runs"][i];
  out << YAML::EndSeq << YAML::EndMap;

  std::ostringstream text;
  text << "# Written by `overtake campaign design " << design_file.filename().string() << "`: " << runs
       << " runs, a maximin Latin hypercube (best of " << candidates << " from seed " << seed << ") over\n";
  for (const DesignKey& k : r.keys) {
    text << "#   " << k.path << ": ";
    if (k.values.empty()) text << "[" << number_text(k.lo) << ", " << number_text(k.hi) << "]";
    else {
      text << "one of";
      for (const std::string& v : k.values) text << " " << v;
    }
    if (k.path == kClosingSpeed) text << " (cars[1].speed = cars[0].speed + closing_speed)";
    if (k.path == kGustAt) text << " (wind.profile.start: when car 2 is there)";
    text << "\n";
  }
  if (to_x_over_L) text << "# time.duration: until car 2 reaches X/L = " << number_text(*to_x_over_L) << " at its closing speed\n";
  text << "# Smallest distance between two runs in the unit cube " << number_text(r.min_distance) << " (random draws of "
       << runs << ": " << number_text(r.random_min_distance) << " on average); centred L2 discrepancy "
       << number_text(r.discrepancy) << " (random: " << number_text(r.random_discrepancy) << ").\n"
       << "# Edit the design file and write this again rather than editing the runs by hand.\n"
       << out.c_str() << "\n";

  write_campaign_file(campaign_file, text.str(), overwrite);
  r.campaign = campaign_file;
  return r;
}

}  // namespace overtake::design
