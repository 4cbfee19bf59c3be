#include "overtake/io/scenario_inputs_io.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>

#include "overtake/base/error.hpp"

namespace overtake::io {

base::ScenarioInputs dataset_scenario_inputs(const SnapshotReader& dataset) {
  const std::string where = dataset.path().string();
  try {
    const YAML::Node c = YAML::Load(dataset.run().configuration);
    const YAML::Node wind = c["wind"], cars = c["cars"];
    if (!c["kind"] || c["kind"].as<std::string>() != "overtaking" || !wind || !cars || !cars.IsSequence() || cars.size() < 2)
      throw base::BadFile(where, "/configuration: expected the configuration of an overtaking scenario with two cars");
    base::ScenarioInputSource s;
    s.wind_speed = wind["speed"].as<double>();
    s.wind_toward_rad = (wind["blows_toward_deg"] ? wind["blows_toward_deg"].as<double>() : 90.0) * std::numbers::pi / 180.0;
    if (const YAML::Node p = wind["profile"]; p && p["type"] && p["type"].as<std::string>() == "one_minus_cosine") {
      s.gust = true;
      s.gust_amplitude = p["amplitude"].as<double>();
      s.gust_start = p["start"].as<double>();
    }
    s.car1_speed = cars[0]["speed"].as<double>();
    s.car2_speed = cars[1]["speed"].as<double>();
    s.car2_x_over_L = cars[1]["x_over_L"] ? cars[1]["x_over_L"].as<double>() : 0.0;
    const auto& info = dataset.cars();
    if (info.size() < 2) throw base::BadFile(where, "/cars: expected two cars");
    s.length = info[0].body.length;
    if (cars[1]["gap"]) {
      s.gap = cars[1]["gap"].as<double>();
    } else {
      const double y0 = cars[0]["y"] ? cars[0]["y"].as<double>() : 0.0, y1 = cars[1]["y"].as<double>();
      s.gap = std::fabs(y1 - y0) - 0.5 * (info[0].body.width + info[1].body.width);
    }
    return base::scenario_inputs(s);
  } catch (const YAML::Exception& e) {
    throw base::BadFile(where, std::string("/configuration: the scenario inputs cannot be read from it: ") + e.what());
  }
}

}  // namespace overtake::io
