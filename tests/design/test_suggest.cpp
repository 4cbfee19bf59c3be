// Where the model needs more runs (CV-Voronoi suggestions) and where its campaign covers the
// scenario space, on synthetic models whose training runs and errors are set by the test.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "overtake/design/suggest.hpp"
#include "overtake/rom/coverage.hpp"

using namespace overtake;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A model whose training runs sit at `inputs` with cross-validated errors `errors` (one car).
rom::Model synthetic(const std::vector<base::ScenarioInputs>& inputs, const std::vector<double>& errors) {
  rom::Model m;
  m.cars.resize(1);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    rom::SourceDataset s;
    s.scenario = "run" + std::to_string(i);
    s.inputs.assign(inputs[i].begin(), inputs[i].end());
    s.cross_validation_error = {errors[i] / 2, errors[i], errors[i] / 3};
    m.sources.push_back(s);
  }
  return m;
}

base::ScenarioInputs at(double across, double gap) { return {across, 0.0, 20.0, 30.0, gap, 0.0, kNaN}; }

}  // namespace

TEST(Suggest, TheNextRunsGoWhereTheModelsErrorIsPlanted) {
  // A 3 x 3 grid of runs over crosswind (-12..12 m/s) and gap (0.75..1.75 m); every run's
  // cross-validated error 5 %, but 40 % at (+12 m/s, 1.25 m).
  std::vector<base::ScenarioInputs> runs;
  std::vector<double> errors;
  std::size_t planted = 0;
  for (double w : {-12.0, 0.0, 12.0})
    for (double g : {0.75, 1.25, 1.75}) {
      if (w == 12.0 && g == 1.25) planted = runs.size();
      runs.push_back(at(w, g));
      errors.push_back(w == 12.0 && g == 1.25 ? 0.40 : 0.05);
    }
  const rom::Model m = synthetic(runs, errors);
  const std::vector<design::Suggestion> s = design::suggest_points(m, 12, 5);
  ASSERT_EQ(s.size(), 12u);
  const rom::CampaignSpace space = rom::campaign_space(m);
  // The first pick: in the planted run's cell, away from the run itself.
  double nearest = std::numeric_limits<double>::infinity();
  std::size_t which = 0;
  for (std::size_t r = 0; r < runs.size(); ++r)
    if (space.distance(s[0].inputs, runs[r]) < nearest) nearest = space.distance(s[0].inputs, runs[r]), which = r;
  EXPECT_EQ(which, planted);
  EXPECT_GT(nearest, 0.15);
  EXPECT_DOUBLE_EQ(s[0].error, 0.40);
  EXPECT_DOUBLE_EQ(s[1].error, 0.20);
  // Each pick halves its cell's error and shares it with the new point's cell: 40 % takes the
  // first four picks (40, 20, 20, 10 % against the others' 5 %) ...
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(s[i].refines, planted) << i;
  // ... and once the planted region is down to 5 % the others get their turn.
  bool elsewhere = false;
  for (const auto& p : s) elsewhere = elsewhere || p.refines != planted;
  EXPECT_TRUE(elsewhere);
  for (const auto& p : s) {  // inputs every run shares stay as they were
    EXPECT_EQ(p.inputs[2], 20.0);
    EXPECT_EQ(p.inputs[3], 30.0);
    EXPECT_TRUE(std::isnan(p.inputs[6]));
  }
}

// A designed campaign draws car 1's speed (20-35 m/s) and the closing speed (5-15 m/s): the two
// speeds' box has corners where car 2 is no faster than car 1. Every suggestion keeps to the
// training runs' closing speeds, so each one overtakes.
TEST(Suggest, SuggestionsKeepToTheTrainingRunsClosingSpeeds) {
  std::vector<base::ScenarioInputs> runs;
  std::vector<double> errors;
  for (int i = 0; i < 12; ++i) {
    const double v1 = 20.0 + 15.0 * ((i * 7) % 12) / 11.0, closing = 5.0 + 10.0 * ((i * 5) % 12) / 11.0;
    runs.push_back({(i % 2 ? 1.0 : -1.0) * (4.0 + i), 0.0, v1, v1 + closing, 0.75 + 0.08 * i, 0.0, kNaN});
    errors.push_back(i == 0 ? 0.3 : 0.05);  // the run at car 1's 20 m/s and the slowest closing speed
  }
  const std::vector<design::Suggestion> s = design::suggest_points(synthetic(runs, errors), 20, 3);
  ASSERT_EQ(s.size(), 20u);
  for (const auto& p : s) {
    const double closing = p.inputs[3] - p.inputs[2];
    EXPECT_GE(closing, 5.0 - 1e-9);
    EXPECT_LE(closing, 15.0 + 1e-9);
  }
}

TEST(Coverage, AScenarioBetweenTwoFarApartTrainingRunsIsFlagged) {
  // Two clusters of runs, crosswind 4-6 and 14-16 m/s at one gap: the middle, 10 m/s, is inside
  // the crosswind's range but far from every run.
  std::vector<base::ScenarioInputs> runs;
  for (double w : {4.0, 5.0, 6.0, 14.0, 15.0, 16.0}) runs.push_back(at(w, 1.0));
  const rom::Model m = synthetic(runs, std::vector<double>(runs.size(), 0.05));
  const rom::Coverage middle = rom::coverage(m, at(10.0, 1.0));
  ASSERT_TRUE(middle.available);
  EXPECT_TRUE(middle.beyond_range.empty());
  EXPECT_FALSE(middle.covered);
  EXPECT_NEAR(middle.spacing, 1.0 / 12.0, 1e-12);
  EXPECT_NEAR(middle.distance, 4.0 / 12.0, 1e-12);
  const rom::Coverage near = rom::coverage(m, at(5.4, 1.0));
  EXPECT_TRUE(near.covered);
  EXPECT_EQ(m.sources[near.nearest].scenario, "run1");
  EXPECT_DOUBLE_EQ(near.nearest_error[1], 0.05);  // the side force's, the largest over the cars
  // Beyond a range by more than a tenth of it: named.
  const rom::Coverage beyond = rom::coverage(m, at(18.0, 1.0));
  EXPECT_FALSE(beyond.covered);
  ASSERT_EQ(beyond.beyond_range.size(), 1u);
  EXPECT_EQ(beyond.beyond_range.front(), "crosswind_across");
  // A gap every run shares: another gap is beyond its (zero) range.
  EXPECT_FALSE(rom::coverage(m, at(5.0, 1.5)).covered);
  // A model without recorded inputs: not available (an older file).
  rom::Model old = m;
  for (auto& s : old.sources) s.inputs.clear();
  EXPECT_FALSE(rom::coverage(old, at(5.0, 1.0)).available);
}
