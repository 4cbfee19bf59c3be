// `overtake campaign suggest`: where a model most needs more training runs.
//
// CV-Voronoi sampling (Xu, Liu, Wang & Jiang 2014, J. Mech. Des. 136(7), 071009): each training
// run owns the part of the campaign's input space nearer to it than to any other run (its
// Voronoi cell, in the scaled scenario inputs of rom/coverage.hpp), and its leave-one-run-out
// error stands for the model's error there. The next run goes into the cell of the largest
// error, at the point of the cell farthest from its run (of a dense Latin-hypercube cloud of
// candidates); for a batch, the chosen point then counts as a run whose cell shares the error,
// halved, with its parent, so the next pick goes elsewhere unless that cell's error is still the
// largest.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "overtake/base/scenario_inputs.hpp"
#include "overtake/rom/model.hpp"

namespace overtake::design {

struct Suggestion {
  base::ScenarioInputs inputs{};
  std::size_t refines = 0;  ///< the training run (index into Model::sources) whose cell it is in
  double error = 0.0;       ///< that cell's error when it was chosen (largest over loads and cars)
};

/// `runs` suggestions for `model` (which must record its runs' inputs and cross-validated errors).
std::vector<Suggestion> suggest_points(const rom::Model& model, int runs, std::uint64_t seed, int candidates = 4000);

/// Writes a campaign of the suggestions: the base scenario and common overrides of
/// `training_campaign` (the campaign the model was trained on), each run's inputs as scenario
/// keys (wind speed and direction, both speeds, the gap, the gust's amplitude and start), lasting
/// until car 2 reaches `to_x_over_L`. Returns the suggestions.
std::vector<Suggestion> write_suggested_campaign(const std::filesystem::path& model_file, const std::filesystem::path& training_campaign,
                                                 int runs, std::uint64_t seed, double to_x_over_L,
                                                 const std::filesystem::path& campaign_file, bool overwrite);

}  // namespace overtake::design
