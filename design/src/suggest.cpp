#include "overtake/design/suggest.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "overtake/base/error.hpp"
#include "overtake/design/design_file.hpp"
#include "overtake/design/sampling.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/text_file.hpp"
#include "overtake/io/yaml_reader.hpp"
#include "overtake/rom/coverage.hpp"
#include "overtake/rom_io/model_file.hpp"

namespace overtake::design {
namespace fs = std::filesystem;
namespace {

double largest(const std::vector<double>& e) {
  double m = 0.0;
  for (double v : e) m = std::max(m, v);
  return m;
}

/// A suggested value for the campaign file, to 1e-4 (mm, mm/s, 1e-4 deg).
YAML::Node scalar(double v) { return io::number_node(std::round(v * 1e4) / 1e4); }

}  // namespace

std::vector<Suggestion> suggest_points(const rom::Model& model, int runs, std::uint64_t seed, int candidates) {
  const rom::CampaignSpace space = rom::campaign_space(model);
  if (space.runs.empty()) throw std::invalid_argument("the model records no scenario inputs of its training runs (train it anew)");
  // The points the cells belong to and their errors: the training runs, then the picks.
  std::vector<base::ScenarioInputs> points = space.runs;
  std::vector<double> error;
  for (const rom::SourceDataset& s : model.sources) {
    if (s.cross_validation_error.empty()) throw std::invalid_argument("the model records no cross-validated errors (train it with cross-validation)");
    error.push_back(largest(s.cross_validation_error));
  }
  std::vector<std::size_t> parent(points.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  // Candidates over the runs' ranges; an input every run shares stays at its value; an input no
  // run has (NaN throughout) stays NaN.
  std::vector<std::size_t> varied;
  for (std::size_t k = 0; k < base::kScenarioInputs; ++k)
    if (space.range[k] > 0.0) varied.push_back(k);
  if (varied.empty()) throw std::invalid_argument("the training runs all have the same scenario inputs: there is no space to fill");
  const Points cloud = maximin_latin_hypercube(candidates, static_cast<int>(varied.size()), seed, 1);
  // Car 2 overtakes: the candidates keep to the closing speeds (car 2's minus car 1's) of the
  // training runs, which each speed's own range alone does not (a designed campaign draws car 1's
  // speed and the closing speed; the corners of the two speeds' box need not overtake at all).
  double closing_lo = std::numeric_limits<double>::infinity(), closing_hi = -closing_lo;
  for (const auto& r : space.runs)
    if (std::isfinite(r[2]) && std::isfinite(r[3])) {
      closing_lo = std::min(closing_lo, r[3] - r[2]);
      closing_hi = std::max(closing_hi, r[3] - r[2]);
    }
  std::vector<base::ScenarioInputs> cand;
  for (const auto& u : cloud) {
    base::ScenarioInputs x{};
    for (std::size_t k = 0; k < base::kScenarioInputs; ++k) {
      bool any = false;
      for (const auto& r : space.runs) any = any || std::isfinite(r[k]);
      x[k] = any ? space.lo[k] : std::numeric_limits<double>::quiet_NaN();
    }
    for (std::size_t j = 0; j < varied.size(); ++j) x[varied[j]] = space.lo[varied[j]] + u[j] * space.range[varied[j]];
    const double closing = x[3] - x[2];
    if (closing_lo <= closing_hi && (closing < closing_lo - 1e-9 || closing > closing_hi + 1e-9)) continue;
    cand.push_back(x);
  }
  if (cand.empty()) throw std::invalid_argument("no candidate keeps to the training runs' closing speeds: raise the candidates");
  std::vector<Suggestion> out;
  std::vector<bool> used(cand.size(), false);
  for (int pick = 0; pick < runs; ++pick) {
    // Each candidate's cell and its distance to the cell's point.
    std::vector<double> far(points.size(), -1.0);
    std::vector<std::size_t> best(points.size(), 0);
    for (std::size_t c = 0; c < cand.size(); ++c) {
      if (used[c]) continue;
      std::size_t owner = 0;
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t p = 0; p < points.size(); ++p) {
        const double dp = space.distance(cand[c], points[p]);
        if (dp < d) d = dp, owner = p;
      }
      if (d > far[owner]) far[owner] = d, best[owner] = c;
    }
    std::size_t cell = points.size();
    for (std::size_t p = 0; p < points.size(); ++p)
      if (far[p] > 0.0 && (cell == points.size() || error[p] > error[cell])) cell = p;
    if (cell == points.size()) break;  // no candidate left
    Suggestion s;
    s.inputs = cand[best[cell]];
    s.refines = parent[cell];
    s.error = error[cell];
    out.push_back(s);
    used[best[cell]] = true;
    error[cell] *= 0.5;
    points.push_back(s.inputs);
    error.push_back(error[cell]);
    parent.push_back(parent[cell]);
  }
  return out;
}

std::vector<Suggestion> write_suggested_campaign(const fs::path& model_file, const fs::path& training_campaign, int runs,
                                                 std::uint64_t seed, double to_x_over_L, const fs::path& campaign_file, bool overwrite) {
  const rom::Model model = rom_io::read_model(model_file);
  std::vector<Suggestion> picks;
  try {
    picks = suggest_points(model, runs, seed);
  } catch (const std::invalid_argument& e) {
    throw base::InputError(model_file.string(), "/sources", e.what());
  }
  // The training campaign's base and common overrides.
  io::YamlDocument doc = io::YamlDocument::load(training_campaign);
  const YAML::Node node = doc.fresh_copy();
  if (!node["kind"] || node["kind"].as<std::string>() != "campaign")
    throw base::InputError(training_campaign.string(), "kind", "expected the campaign the model was trained on (kind campaign)");
  const io::Study study = io::load_study(training_campaign);
  std::vector<io::Override> common;
  if (node["set"])
    for (auto it = node["set"].begin(); it != node["set"].end(); ++it)
      common.push_back({it->first.as<std::string>(), it->second, training_campaign.string() + ": set." + it->first.as<std::string>()});
  const base::Scenario base_scenario = io::load_scenario(study.base_file, common);
  const auto& cars = base_scenario.overtaking.cars;
  if (base_scenario.kind != base::ScenarioKind::overtaking || cars.size() < 2)
    throw base::InputError(study.base_file.string(), "cars", "suggestions need an overtaking base scenario of two cars");
  const bool gust = base_scenario.overtaking.wind.temporal == base::WindTemporal::one_minus_cosine;

  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "kind" << YAML::Value << "campaign";
  out << YAML::Key << "name" << YAML::Value << (study.name + "_suggested");
  const fs::path out_dir = fs::absolute(campaign_file).parent_path();
  out << YAML::Key << "base" << YAML::Value << fs::relative(fs::absolute(study.base_file), out_dir).generic_string();
  out << YAML::Key << "parallel" << YAML::Value << 1;
  if (node["set"]) out << YAML::Key << "set" << YAML::Value << node["set"];
  out << YAML::Key << "runs" << YAML::Value << YAML::BeginSeq;
  std::ostringstream header;
  header << "# Written by `overtake campaign suggest " << model_file.filename().string() << "`: " << picks.size()
         << " runs where the model's cross-validated error is largest (CV-Voronoi, Xu et al. 2014; docs/scenarios.md)\n";
  for (std::size_t i = 0; i < picks.size(); ++i) {
    const Suggestion& s = picks[i];
    char name[64];
    std::snprintf(name, sizeof name, "%s_s%03zu", study.name.c_str(), i + 1);
    const double across = s.inputs[0], along = s.inputs[1];
    const double v1 = s.inputs[2], v2 = s.inputs[3], closing = v2 - v1;
    std::vector<std::pair<std::string, YAML::Node>> values = {
        {"wind.speed", scalar(std::hypot(across, along))},
        {"wind.blows_toward_deg", scalar(std::atan2(across, along) * 180.0 / std::numbers::pi)},
        {"cars[0].speed", scalar(v1)},
        {"cars[1].speed", scalar(v2)},
        {"cars[1].gap", scalar(s.inputs[4])}};
    if (!(closing > 0.0))
      throw base::InputError(model_file.string(), "/sources", "a suggestion has car 2 no faster than car 1: the training runs' speeds do not overtake");
    if (gust) {
      values.push_back({"wind.profile.amplitude", scalar(s.inputs[5])});
      if (std::isfinite(s.inputs[6]))
        values.push_back({"wind.profile.start", scalar(std::max(0.0, (s.inputs[6] - cars[1].x_over_L) * cars[0].body.length / closing))});
    }
    values.push_back({"time.duration", scalar(std::ceil((to_x_over_L - cars[1].x_over_L) * cars[0].body.length / closing * 100.0) / 100.0)});
    std::vector<io::Override> overrides = common;
    for (const auto& [k, v] : values) overrides.push_back({k, v, std::string("suggestion ") + name + ", " + k});
    try {
      (void)io::load_scenario(study.base_file, overrides);
    } catch (const base::InputError& e) {
      throw base::InputError(model_file.string(), "/sources", std::string("suggestion ") + name + " is not a valid scenario: " + e.what());
    }
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << name << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : values) out << YAML::Key << k << YAML::Value << v;
    out << YAML::EndMap << YAML::EndMap;
    char line[256];
    std::snprintf(line, sizeof line, "#   %s: in the cell of %s (its error %.1f %%)\n", name, model.sources[s.refines].scenario.c_str(),
                  100.0 * s.error);
    header << line;
  }
  out << YAML::EndSeq << YAML::EndMap;
  write_campaign_file(campaign_file, header.str() + out.c_str() + "\n", overwrite);
  return picks;
}

}  // namespace overtake::design
