// Campaign and sweep files: grid expansion, explicit runs, and a bad run that does not stop the others.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "overtake/io/scenario_io.hpp"

namespace fs = std::filesystem;
using namespace overtake::base;
using namespace overtake::io;

namespace {
const fs::path kScenarios = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios";

fs::path write_study(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_study_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << "base: " << (kScenarios / "paper_overtaking.yaml").string() << "\n" << text;
  return p;
}
}  // namespace

TEST(Study, ExampleCampaignExpandsTheGridThenTheRuns) {
  const Study st = load_study(kScenarios / "campaign_example.yaml");
  EXPECT_EQ(st.kind, StudyKind::campaign);
  ASSERT_EQ(st.runs.size(), 5u);  // 2 x 2 grid + 1 explicit run
  EXPECT_EQ(st.runs[0].name, "speed-5.0__gap-0.75");
  EXPECT_EQ(st.runs[3].name, "speed-10.0__gap-1.25");
  EXPECT_EQ(st.runs[4].name, "forced_sway");
  ASSERT_TRUE(st.runs[1].scenario);
  EXPECT_DOUBLE_EQ(st.runs[1].scenario->overtaking.wind.speed, 5.0);
  const auto& cars = st.runs[1].scenario->overtaking.cars;
  EXPECT_NEAR(cars[1].y - 0.5 * (cars[0].body.width + cars[1].body.width), 1.25, 1e-12);
  ASSERT_TRUE(st.runs[4].scenario);
  EXPECT_EQ(st.runs[4].scenario->overtaking.coupling, CouplingMode::forced);
  EXPECT_DOUBLE_EQ(st.runs[4].scenario->overtaking.cars[1].forced.sway_frequency, 1.3);
  EXPECT_EQ(st.runs[4].scenario->name, "example_forced_sway");
}

TEST(Study, ABadRunCarriesItsErrorAndTheOthersStayValid) {
  const fs::path p = write_study("bad_run.yaml", R"(kind: campaign
name: c
grid:
  wind.speed: [5.0, -3.0, 10.0]
)");
  const Study st = load_study(p);
  ASSERT_EQ(st.runs.size(), 3u);
  EXPECT_TRUE(st.runs[0].scenario);
  EXPECT_FALSE(st.runs[1].scenario);
  EXPECT_NE(st.runs[1].error.find("wind.speed"), std::string::npos) << st.runs[1].error;
  EXPECT_NE(st.runs[1].error.find("'-3.0'"), std::string::npos) << st.runs[1].error;
  EXPECT_TRUE(st.runs[2].scenario);
}

TEST(Study, CommonOverridesApplyToEveryRunBeforeItsOwn) {
  const fs::path p = write_study("common.yaml", R"(kind: campaign
name: c
set: {cfd.grid: coarse, wind.speed: 3.0}
grid:
  cars[1].gap: [0.5, 2.0]
runs:
  - {name: windy, set: {wind.speed: 12.0}}
)");
  const Study st = load_study(p);
  ASSERT_EQ(st.runs.size(), 3u);
  for (const StudyRun& r : st.runs) {
    ASSERT_TRUE(r.scenario) << r.error;
    EXPECT_EQ(r.scenario->cfd.grid, "coarse");
  }
  EXPECT_DOUBLE_EQ(st.runs[0].scenario->overtaking.wind.speed, 3.0);
  EXPECT_DOUBLE_EQ(st.runs[2].scenario->overtaking.wind.speed, 12.0);  // the run's own value wins
}

TEST(Study, SweepMapsAndStudyErrors) {
  const Study sw = load_study(kScenarios / "sweep_example.yaml");
  EXPECT_EQ(sw.kind, StudyKind::sweep);
  EXPECT_EQ(sw.runs.size(), 25u);
  ASSERT_EQ(sw.maps.size(), 2u);
  EXPECT_EQ(sw.maps[0].metric, "min_clearance");
  EXPECT_THROW(load_study(write_study("empty.yaml", "kind: sweep\nname: s\n")), InputError);
  EXPECT_THROW(load_study(write_study("grid_scalar.yaml", "kind: sweep\nname: s\ngrid: {wind.speed: 5}\n")), InputError);
  EXPECT_THROW(load_study(write_study("bad_kind.yaml", "kind: party\nname: s\ngrid: {wind.speed: [5]}\n")), InputError);
  EXPECT_THROW(load_study(write_study("dup.yaml", "kind: campaign\nname: s\nruns: [{name: a, set: {}}, {name: a, set: {}}]\n")),
               InputError);
  EXPECT_THROW(load_study(write_study("typo.yaml", "kind: campaign\nname: s\nruns: [{name: a, sett: {}}]\n")), InputError);
}

// Replicas (docs/verification.md, "The full-order ensemble"): each run and its reruns moved by a
// millimetre or two, named <run>_r<k>, grouped under the run; replica 0 is the run itself, with
// the configuration (and so the fingerprint) it had before replicas existed.
TEST(Study, ReplicasExpandEachRunIntoAGroupOffsetByMillimetres) {
  const fs::path p = write_study("replicas.yaml", R"(kind: campaign
name: c
replicas: 3
runs:
  - {name: a, set: {wind.speed: 8.0}}
  - {name: b, replicas: 1, set: {wind.speed: 12.0}}
)");
  const Study st = load_study(p);
  ASSERT_EQ(st.runs.size(), 4u);
  const char* names[] = {"a", "a_r1", "a_r2", "b"};
  const int replica[] = {0, 1, 2, 0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(st.runs[i].name, names[i]);
    EXPECT_EQ(st.runs[i].group, i < 3 ? "a" : "b");
    EXPECT_EQ(st.runs[i].replica, replica[i]);
    ASSERT_TRUE(st.runs[i].scenario) << st.runs[i].error;
    EXPECT_EQ(st.runs[i].scenario->overtaking.replica, replica[i]);
  }
  // Car 2 (left of car 1) moves away from it: +1 mm, then -1 mm.
  const auto y2 = [&](std::size_t i) { return st.runs[i].scenario->overtaking.cars[1].y; };
  EXPECT_NEAR(y2(1) - y2(0), 1.0e-3, 1e-12);
  EXPECT_NEAR(y2(2) - y2(0), -1.0e-3, 1e-12);
  EXPECT_DOUBLE_EQ(replica_gap_offset(3), 2.0e-3);
  EXPECT_DOUBLE_EQ(replica_gap_offset(4), -2.0e-3);
  // Replica 0 records no replica key; the others do.
  EXPECT_EQ(st.runs[0].scenario->effective_yaml.find("replica"), std::string::npos);
  EXPECT_NE(st.runs[1].scenario->effective_yaml.find("replica: 1"), std::string::npos);
  // The ROM runs of a sweep are deterministic: replicas there are refused, by name.
  try {
    load_study(write_study("sweep_replicas.yaml", "kind: sweep\nname: s\nreplicas: 2\ngrid: {wind.speed: [5.0]}\n"));
    FAIL() << "a sweep with replicas must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("replicas"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_study(write_study("zero.yaml", "kind: campaign\nname: s\nreplicas: 0\nruns: [{name: a, set: {}}]\n")), InputError);
  // A single body has no cars to move apart: its replicas carry a clear error (the run itself is valid).
  const fs::path single = p.parent_path() / "single_replicas.yaml";
  std::ofstream(single) << "kind: campaign\nname: s\nbase: " << (kScenarios / "cylinder_re100.yaml").string()
                        << "\nreplicas: 2\nruns: [{name: a, set: {}}]\n";
  const Study sb = load_study(single);
  ASSERT_EQ(sb.runs.size(), 2u);
  EXPECT_TRUE(sb.runs[0].scenario) << sb.runs[0].error;
  EXPECT_FALSE(sb.runs[1].scenario);
  EXPECT_NE(sb.runs[1].error.find("overtaking scenarios only"), std::string::npos) << sb.runs[1].error;
}
