// Where a model's training campaign covers the scenario space, in the scenario inputs
// (base/scenario_inputs.hpp) its training runs were made at.
//
// Distances are Euclidean in the inputs scaled by the training runs' range of each (the unit cube
// of the campaign); an input every run shares (a range of zero) counts in units of 1 of its own
// unit. The campaign's spacing is the median, over the training runs, of the distance to the
// nearest other run. A scenario is outside the covered region when it is farther from every
// training run than kCoverageFactor spacings, or beyond the training range of an input by more
// than a tenth of that range: between two far-apart training runs is such a place even when each
// input alone is inside its range. Its nearest run's cross-validated error says how well the model
// did on the runs it has there.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "overtake/base/scenario_inputs.hpp"
#include "overtake/rom/model.hpp"

namespace overtake::rom {

inline constexpr double kCoverageFactor = 1.5;

struct Coverage {
  bool available = false;        ///< the model records its training runs' inputs
  std::size_t nearest = 0;       ///< index into Model::sources
  double distance = std::numeric_limits<double>::infinity();  ///< scaled distance to it
  double spacing = 0.0;          ///< the campaign's spacing (median nearest-neighbour distance)
  std::vector<std::string> beyond_range;  ///< inputs beyond the training range (names)
  bool covered = false;
  /// The nearest run's cross-validated error, the largest over the cars: drag, side force, yaw
  /// moment (RMS error / the campaign's peak-to-peak of the load); NaN when the model has none.
  std::array<double, 3> nearest_error{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::quiet_NaN()};
};

/// The training runs' inputs scaled to the campaign's unit cube (rows: runs), and the scale.
struct CampaignSpace {
  std::array<double, base::kScenarioInputs> lo{}, range{};
  std::vector<base::ScenarioInputs> runs;  ///< as recorded
  double distance(const base::ScenarioInputs& a, const base::ScenarioInputs& b) const;
  double spacing() const;
};

/// Empty `runs` when the model records no inputs.
CampaignSpace campaign_space(const Model& model);
Coverage coverage(const Model& model, const base::ScenarioInputs& scenario);

}  // namespace overtake::rom
