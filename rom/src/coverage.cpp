#include "overtake/rom/coverage.hpp"

#include <algorithm>
#include <cmath>

namespace overtake::rom {

double CampaignSpace::distance(const base::ScenarioInputs& a, const base::ScenarioInputs& b) const {
  double s = 0.0;
  for (std::size_t k = 0; k < base::kScenarioInputs; ++k) {
    if (!std::isfinite(a[k]) || !std::isfinite(b[k])) continue;  // not applicable to one of them
    const double d = (a[k] - b[k]) / (range[k] > 0.0 ? range[k] : 1.0);
    s += d * d;
  }
  return std::sqrt(s);
}

double CampaignSpace::spacing() const {
  if (runs.size() < 2) return 0.0;
  std::vector<double> nearest;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < runs.size(); ++j)
      if (j != i) best = std::min(best, distance(runs[i], runs[j]));
    nearest.push_back(best);
  }
  std::sort(nearest.begin(), nearest.end());
  const std::size_t n = nearest.size();
  return n % 2 ? nearest[n / 2] : 0.5 * (nearest[n / 2 - 1] + nearest[n / 2]);
}

CampaignSpace campaign_space(const Model& model) {
  CampaignSpace space;
  for (const SourceDataset& s : model.sources) {
    if (s.inputs.size() != base::kScenarioInputs) return CampaignSpace{};
    base::ScenarioInputs x{};
    std::copy(s.inputs.begin(), s.inputs.end(), x.begin());
    space.runs.push_back(x);
  }
  for (std::size_t k = 0; k < base::kScenarioInputs; ++k) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& x : space.runs)
      if (std::isfinite(x[k])) lo = std::min(lo, x[k]), hi = std::max(hi, x[k]);
    space.lo[k] = std::isfinite(lo) ? lo : 0.0;
    space.range[k] = std::isfinite(lo) ? hi - lo : 0.0;
  }
  return space;
}

Coverage coverage(const Model& model, const base::ScenarioInputs& scenario) {
  Coverage c;
  const CampaignSpace space = campaign_space(model);
  if (space.runs.empty()) return c;
  c.available = true;
  for (std::size_t i = 0; i < space.runs.size(); ++i) {
    const double d = space.distance(scenario, space.runs[i]);
    if (d < c.distance) c.distance = d, c.nearest = i;
  }
  c.spacing = space.spacing();
  for (std::size_t k = 0; k < base::kScenarioInputs; ++k) {
    if (!std::isfinite(scenario[k])) continue;
    const double margin = space.range[k] > 0.0 ? 0.1 * space.range[k] : 1e-9 * std::max(1.0, std::fabs(space.lo[k]));
    bool any = false;
    for (const auto& x : space.runs) any = any || std::isfinite(x[k]);
    if (!any) continue;  // no run had it (a gust position, say): the amplitude tells
    if (scenario[k] < space.lo[k] - margin || scenario[k] > space.lo[k] + space.range[k] + margin)
      c.beyond_range.push_back(base::kScenarioInputNames[k]);
  }
  c.covered = c.beyond_range.empty() && c.distance <= kCoverageFactor * c.spacing;
  const std::vector<double>& e = model.sources[c.nearest].cross_validation_error;
  if (e.size() >= 3 && e.size() % 3 == 0)
    for (std::size_t k = 0; k < 3; ++k) {
      double worst = 0.0;
      for (std::size_t car = 0; car * 3 < e.size(); ++car) worst = std::max(worst, e[3 * car + k]);
      c.nearest_error[k] = worst;
    }
  return c;
}

}  // namespace overtake::rom
