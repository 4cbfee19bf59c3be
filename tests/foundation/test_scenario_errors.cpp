// Every kind of bad scenario input gives a clear error naming the file, the key path and what is
// allowed. One table row per bad input, each asserted on its message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "overtake/io/scenario_io.hpp"

namespace fs = std::filesystem;
using namespace overtake::base;
using namespace overtake::io;

namespace {

const fs::path kScenarios = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios";

const char* kGood = R"(
kind: overtaking
name: good
time: {step: 0.001, duration: 2.0}
wind: {speed: 10, blows_toward_deg: 90}
cars:
  - {name: a, vehicle: ../vehicles/sedan.yaml, speed: 20}
  - {name: b, vehicle: ../vehicles/sedan.yaml, speed: 30, x_over_L: -6, gap: 1.0}
)";

struct BadInput {
  std::string what;
  std::function<void(YAML::Node&)> mutate;
  std::vector<std::string> expected;  // every piece must appear in the message
};

void set(YAML::Node& n, const std::string& path, const YAML::Node& v) { set_by_path(n, path, v, "test"); }

std::string parse_error(const YAML::Node& node) {
  try {
    parse_scenario(YamlDocument::from_node(node, "bad.yaml", kScenarios));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ScenarioErrors, GoodBaseParses) {
  YAML::Node n = YAML::Load(kGood);
  EXPECT_EQ(parse_error(n), "");
}

TEST(ScenarioErrors, EveryBadInputNamesFileKeyAndWhatIsAllowed) {
  const std::vector<BadInput> table = {
      {"unknown top-level key", [](YAML::Node& n) { n["duraton"] = 3; }, {"bad.yaml", "duraton", "unknown key", "allowed here"}},
      {"unknown nested key", [](YAML::Node& n) { set(n, "wind.sped", YAML::Node(3)); }, {"wind.sped", "unknown key", "'speed'"}},
      {"missing required key", [](YAML::Node& n) { n["time"].remove("duration"); }, {"time.duration", "missing required key"}},
      {"missing section", [](YAML::Node& n) { n.remove("wind"); }, {"wind", "missing required key"}},
      {"missing kind", [](YAML::Node& n) { n.remove("kind"); }, {"kind", "missing", "'overtaking'"}},
      {"wrong kind", [](YAML::Node& n) { n["kind"] = "race"; }, {"kind", "'overtaking', 'single_body' or 'vehicle_only'", "'race'"}},
      {"wrong type: text for a number", [](YAML::Node& n) { set(n, "wind.speed", YAML::Node("fast")); }, {"wind.speed", "finite number", "'fast'"}},
      {"wrong type: list for a number", [](YAML::Node& n) { set(n, "time.step", YAML::Load("[1, 2]")); }, {"time.step", "single value", "list"}},
      {"wrong type: number for a mapping", [](YAML::Node& n) { n["wind"] = 3; }, {"wind", "mapping"}},
      {"NaN", [](YAML::Node& n) { set(n, "wind.speed", YAML::Load(".nan")); }, {"wind.speed", "finite number", ".nan"}},
      {"infinity", [](YAML::Node& n) { set(n, "cars[0].speed", YAML::Load(".inf")); }, {"cars[0].speed", "finite number", ".inf"}},
      {"negative speed", [](YAML::Node& n) { set(n, "cars[1].speed", YAML::Node(-5)); }, {"cars[1].speed", "[0, 100]", "'-5'"}},
      {"zero time step", [](YAML::Node& n) { set(n, "time.step", YAML::Node(0)); }, {"time.step", "(0, 1]", "'0'"}},
      {"step longer than duration", [](YAML::Node& n) { set(n, "time.step", YAML::Node(0.9)); set(n, "time.duration", YAML::Node(0.5)); }, {"time.step", "longer than the duration"}},
      {"bad enum", [](YAML::Node& n) { n["coupling"] = "both-ways"; }, {"coupling", "'two-way', 'one-way', 'uncoupled' or 'forced'", "'both-ways'"}},
      {"bad grid preset", [](YAML::Node& n) { set(n, "cfd.grid", YAML::Node("ultra")); }, {"cfd.grid", "'coarse', 'medium', 'default' or 'fine'", "'ultra'"}},
      {"non-integer dimension", [](YAML::Node& n) { set(n, "cfd.dimension", YAML::Node(2.5)); }, {"cfd.dimension", "integer", "'2.5'"}},
      {"dimension out of range", [](YAML::Node& n) { set(n, "cfd.dimension", YAML::Node(4)); }, {"cfd.dimension", "[2, 3]"}},
      {"bad interface kernel", [](YAML::Node& n) { set(n, "cfd.interface_kernel", YAML::Node("gauss")); }, {"cfd.interface_kernel", "'linear', 'smooth', 'area' or 'markers'", "'gauss'"}},
      {"plan-view relaxation in 3D", [](YAML::Node& n) { set(n, "cfd.dimension", YAML::Node(3)); set(n, "cfd.plan_view_relaxation_rate", YAML::Node(5)); },
       {"cfd.plan_view_relaxation_rate", "plan-view", "3D"}},
      {"negative plan-view relaxation", [](YAML::Node& n) { set(n, "cfd.plan_view_relaxation_rate", YAML::Node(-1)); }, {"cfd.plan_view_relaxation_rate", "[0, 1000]"}},
      {"interface band too wide", [](YAML::Node& n) { set(n, "cfd.interface_width_cells", YAML::Node(8)); }, {"cfd.interface_width_cells", "[0.5, 4]"}},
      {"no flow step per exchange", [](YAML::Node& n) { set(n, "time.min_flow_substeps", YAML::Node(0)); }, {"time.min_flow_substeps", "[1, 16]"}},
      {"surface pressure series in an overtaking run", [](YAML::Node& n) { set(n, "output.surface_pressure_every_steps", YAML::Node(5)); },
       {"output.surface_pressure_every_steps", "single-body option", "every snapshot"}},
      {"missing vehicle file", [](YAML::Node& n) { set(n, "cars[0].vehicle", YAML::Node("nope.yaml")); }, {"cars[0].vehicle", "not found", "nope.yaml"}},
      {"duplicate car name", [](YAML::Node& n) { set(n, "cars[1].name", YAML::Node("a")); }, {"cars[1].name", "used twice"}},
      {"both y and gap", [](YAML::Node& n) { set(n, "cars[1].y", YAML::Node(3.0)); }, {"cars[1]", "exactly one of 'y'"}},
      {"neither y nor gap", [](YAML::Node& n) { n["cars"][1].remove("gap"); }, {"cars[1]", "exactly one of 'y'"}},
      {"gap on the reference car", [](YAML::Node& n) { set(n, "cars[0].gap", YAML::Node(1.0)); }, {"cars[0].gap", "reference car"}},
      {"X/L on the reference car", [](YAML::Node& n) { set(n, "cars[0].x_over_L", YAML::Node(-1.0)); }, {"cars[0].x_over_L", "[0, 0]"}},
      {"zero gap", [](YAML::Node& n) { set(n, "cars[1].gap", YAML::Node(0.0)); }, {"cars[1].gap", "(0, 50]"}},
      {"overlapping cars", [](YAML::Node& n) { set(n, "cars[1].x_over_L", YAML::Node(0.0)); n["cars"][1].remove("gap"); set(n, "cars[1].y", YAML::Node(0.5)); }, {"cars[1]", "overlaps car 'a'"}},
      {"empty car list", [](YAML::Node& n) { n["cars"] = YAML::Load("[]"); }, {"cars", "non-empty list"}},
      {"car item not a mapping", [](YAML::Node& n) { n["cars"][1] = 5; }, {"cars", "item 1 is not a mapping"}},
      {"forced section without forced coupling", [](YAML::Node& n) { set(n, "cars[0].forced", YAML::Load("{sway_amplitude: 0.1}")); }, {"cars[0].forced", "only with coupling: forced"}},
      {"forced coupling without sections", [](YAML::Node& n) { n["coupling"] = "forced"; }, {"cars[0].forced", "needs a 'forced'"}},
      {"bad wind profile", [](YAML::Node& n) { set(n, "wind.profile", YAML::Load("{type: gusty}")); }, {"wind.profile.type", "'constant', 'step' or 'one_minus_cosine'"}},
      {"gust without rise time", [](YAML::Node& n) { set(n, "wind.profile", YAML::Load("{type: one_minus_cosine, start: 1, amplitude: 5}")); }, {"wind.profile.rise_time", "missing required key"}},
      {"step key on a constant profile", [](YAML::Node& n) { set(n, "wind.profile", YAML::Load("{type: constant, time: 1}")); }, {"wind.profile.time", "unknown key"}},
      {"zone end before start", [](YAML::Node& n) { set(n, "wind.zone", YAML::Load("{x_start: 10, x_end: 5}")); }, {"wind.zone.x_end", "x_end > x_start"}},
      {"zone ramps too long", [](YAML::Node& n) { set(n, "wind.zone", YAML::Load("{x_start: 0, x_end: 10, ramp_length: 6}")); }, {"wind.zone.ramp_length", "longer than the zone"}},
      {"turbulence intensity too large", [](YAML::Node& n) { set(n, "wind.turbulence", YAML::Load("{intensity: 3, length_scale: 10}")); }, {"wind.turbulence.intensity", "[0, 1]"}},
      {"negative seed", [](YAML::Node& n) { set(n, "wind.turbulence", YAML::Load("{intensity: 0.1, length_scale: 10, seed: -1}")); }, {"wind.turbulence.seed", "non-negative integer"}},
      {"bad driver mode", [](YAML::Node& n) { set(n, "cars[0].driver", YAML::Load("{mode: autopilot}")); }, {"cars[0].driver.mode", "'ramp_steer', 'lane_keeping' or 'lane_change'"}},
      {"lane-keeping key on fixed steering", [](YAML::Node& n) { set(n, "cars[0].driver", YAML::Load("{mode: fixed_steering, preview_time: 1}")); }, {"cars[0].driver.preview_time", "unknown key"}},
      {"bad boolean", [](YAML::Node& n) { set(n, "cars[0].driver", YAML::Load("{hold_speed: maybe}")); }, {"cars[0].driver.hold_speed", "true or false", "'maybe'"}},
      {"road friction zero", [](YAML::Node& n) { set(n, "road.friction", YAML::Node(0)); }, {"road.friction", "(0, 1.5]"}},
      {"bad scenario name", [](YAML::Node& n) { n["name"] = "my run/1"; }, {"name", "letters, digits"}},
      {"output interval zero", [](YAML::Node& n) { set(n, "output.snapshot_every_steps", YAML::Node(0)); }, {"output.snapshot_every_steps", "integer", ">= 1"}},
  };
  for (const BadInput& row : table) {
    SCOPED_TRACE(row.what);
    YAML::Node n = YAML::Load(kGood);
    row.mutate(n);
    const std::string msg = parse_error(n);
    ASSERT_FALSE(msg.empty()) << "no error for: " << row.what;
    EXPECT_EQ(msg.rfind("bad.yaml: ", 0), 0u) << msg;  // the file comes first
    for (const std::string& piece : row.expected) EXPECT_NE(msg.find(piece), std::string::npos) << "'" << piece << "' not in: " << msg;
  }
}

TEST(ScenarioErrors, ErrorsInFilesGiveTheLine) {
  const fs::path dir = fs::temp_directory_path() / "overtake_test_scenario_errors";
  fs::create_directories(dir);
  const fs::path file = dir / "bad_line.yaml";
  {
    std::ofstream out(file);
    out << "kind: vehicle_only\nname: x\ntime: {duration: 1}\ncar:\n  vehicle: " << (kScenarios / "../vehicles/sedan.yaml").string()
        << "\n  speed: 200\nloads:\n  - {component: Fy, shape: step, value: 1}\n";
  }
  try {
    load_scenario(file);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("car.speed (line 6)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'200'"), std::string::npos) << msg;
  }
}

TEST(ScenarioErrors, UnreadableAndMalformedFiles) {
  try {
    load_scenario("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scenario.yaml: no such YAML file"), std::string::npos) << e.what();
  }
  try {
    parse_scenario("kind: [overtaking\n", "broken.yaml", kScenarios);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml: not valid YAML"), std::string::npos) << e.what();
  }
  try {
    parse_scenario("- just\n- a list\n", "list.yaml", kScenarios);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mapping of keys at the top level"), std::string::npos) << e.what();
  }
}

TEST(ScenarioErrors, BadVehicleBodyData) {
  const fs::path dir = fs::temp_directory_path() / "overtake_test_scenario_errors";
  fs::create_directories(dir);
  const fs::path vehicle = dir / "bad_vehicle.yaml";
  {
    std::ofstream out(vehicle);
    out << "body: {length: 4.0, width: 1.8, height: 1.4, wheelbase: 4.5, frontal_area: 2.2, front_to_reference: 2.0, "
           "reference_height: 0.3}\n";
  }
  try {
    load_body_dimensions(vehicle);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body.wheelbase"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("shorter than the body length"), std::string::npos) << e.what();
  }
}
