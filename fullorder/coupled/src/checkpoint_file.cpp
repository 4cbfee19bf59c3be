#include "overtake/coupled/checkpoint_file.hpp"

namespace overtake::coupled {

namespace h5 = io::h5;

namespace {

// Datasets named "a/b/c" go into nested groups.
void write_nested(h5::Group& g, const std::string& name, const std::vector<double>& values) {
  const std::size_t slash = name.find('/');
  if (slash == std::string::npos) return g.write(name, std::span<const double>(values));
  const std::string part = name.substr(0, slash);
  h5::Group sub = g.exists(part) ? g.group(part) : g.create_group(part);
  write_nested(sub, name.substr(slash + 1), values);
}

std::vector<double> read_nested(const h5::Group& g, const std::string& name) {
  const std::size_t slash = name.find('/');
  if (slash == std::string::npos) return g.read_doubles(name);
  return read_nested(g.group(name.substr(0, slash)), name.substr(slash + 1));
}

}  // namespace

void write_flow_checkpoint(h5::Group& parent, const std::string& name, const cfd::FlowCheckpoint& c) {
  h5::Group flow = parent.create_group(name);
  flow.set_attribute("time", c.time);
  flow.set_attribute("steps", static_cast<std::int64_t>(c.steps));
  flow.set_attribute("dt", c.dt);
  flow.set_attribute("restart_history", static_cast<std::int64_t>(c.restart_history ? 1 : 0));
  std::vector<std::string> names;
  for (const auto& [array, values] : c.arrays) {
    write_nested(flow, array, values);
    names.push_back(array);
  }
  flow.set_attribute("arrays", names);
}

cfd::FlowCheckpoint read_flow_checkpoint(const h5::Group& flow) {
  cfd::FlowCheckpoint c;
  c.time = flow.attribute_double("time");
  c.steps = static_cast<long>(flow.attribute_int("steps"));
  c.dt = flow.attribute_double("dt");
  c.restart_history = flow.attribute_int("restart_history") != 0;
  for (const std::string& name : flow.attribute_strings("arrays")) c.arrays.emplace_back(name, read_nested(flow, name));
  return c;
}

}  // namespace overtake::coupled
