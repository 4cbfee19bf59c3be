#include "overtake/vehicle_io/spec_io.hpp"

#include <cmath>
#include <string>

#include "overtake/base/error.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/yaml_reader.hpp"
#include "overtake/vehicle/tire/tir_file.hpp"

namespace overtake::vehicle_io {
namespace {

using io::Range;
using io::Section;

Eigen::Vector3d read_point(Section& s, const std::string& key) {
  std::vector<double> v;
  s.required(key, v, 3, Range::closed(-3.0, 3.0));
  return {v[0], v[1], v[2]};
}

void read_axle(Section& root, const std::string& key, vehicle::AxleSpec& a, bool front) {
  Section s = root.child(key);
  a.key = key;
  s.required_enum("template", a.kind, {{"macpherson", vehicle::suspension::Template::macpherson},
                                       {"multilink", vehicle::suspension::Template::multilink}});
  s.required("half_track", a.half_track, Range{0.3, 1.5, true, true});
  s.required("unsprung_mass", a.unsprung_mass, Range::positive());
  s.required("spin_inertia", a.spin_inertia, Range::positive());
  a.steered = front;
  a.driven = !front;
  s.optional("steered", a.steered);
  s.optional("driven", a.driven);

  Section h = s.child("hardpoints");
  a.links.clear();
  a.strut.reset();
  if (a.kind == vehicle::suspension::Template::macpherson) {
    const Eigen::Vector3d outer = read_point(h, "lower_arm_outer");
    a.links.push_back({"lower_arm_front", read_point(h, "lower_arm_front"), outer, false});
    a.links.push_back({"lower_arm_rear", read_point(h, "lower_arm_rear"), outer, false});
    const Eigen::Vector3d tie_inner = read_point(h, "tie_rod_inner");
    a.links.push_back({"tie_rod", tie_inner, read_point(h, "tie_rod_outer"), a.steered});
    vehicle::suspension::StrutGuide strut{read_point(h, "strut_top"), read_point(h, "strut_lower")};
    a.strut = strut;
    // The coil-over sits on the strut: spring and damper act along the strut axis.
    a.spring_chassis = a.damper_chassis = strut.top_mount;
    a.spring_carrier = a.damper_carrier = strut.carrier_point;
  } else {
    const Eigen::Vector3d upper = read_point(h, "upper_arm_outer");
    a.links.push_back({"upper_arm_front", read_point(h, "upper_arm_front"), upper, false});
    a.links.push_back({"upper_arm_rear", read_point(h, "upper_arm_rear"), upper, false});
    const Eigen::Vector3d lat_in = read_point(h, "lateral_inner");
    a.links.push_back({"lateral", lat_in, read_point(h, "lateral_outer"), false});
    const Eigen::Vector3d trail_in = read_point(h, "trailing_inner");
    a.links.push_back({"trailing", trail_in, read_point(h, "trailing_outer"), false});
    const Eigen::Vector3d toe_in = read_point(h, "toe_link_inner");
    a.links.push_back({"toe_link", toe_in, read_point(h, "toe_link_outer"), a.steered});
    a.spring_chassis = read_point(h, "spring_chassis");
    a.spring_carrier = read_point(h, "spring_carrier");
    a.damper_chassis = read_point(h, "damper_chassis");
    a.damper_carrier = read_point(h, "damper_carrier");
  }
  h.finish();
  for (const auto& link : a.links)
    if (link.chassis.y() >= link.carrier.y() || link.chassis.y() > 0.0)
      h.fail(link.name == "tie_rod" ? "tie_rod_inner" : link.name + (a.kind == vehicle::suspension::Template::macpherson ? "" : "_inner"),
             "a link's chassis end must lie inboard of the wheel centre and of its carrier end (y < 0 and "
             "y_chassis < y_carrier, relative to the left wheel centre)");

  Section spring = s.child("spring");
  spring.required("rate", a.spring_rate, Range::positive());
  spring.finish();
  Section damper = s.child("damper");
  damper.required("damping", a.damping, Range::positive());
  damper.finish();
  Section arb = s.child_or_empty("anti_roll_bar");
  arb.optional("rate", a.anti_roll_rate, Range::non_negative());
  arb.finish();
  Section bump = s.child_or_empty("bump_stop");
  bump.optional("clearance", a.bump_stop_clearance, Range{0.01, 0.2, true, true});
  bump.optional("rate", a.bump_stop_rate, Range::non_negative());
  bump.finish();
  s.finish();
}

}  // namespace


vehicle::VehicleSpec read_vehicle_spec(io::YamlDocument& doc) {
  vehicle::VehicleSpec spec;
  spec.file = doc.name();
  Section root = doc.root();
  std::string type, templ;
  root.required("type", type);
  if (type != "vehicle") root.fail("type", "expected 'vehicle', got '" + type + "'");
  root.required("template", templ);
  // The one layout the model has: MacPherson front, multi-link rear ("sedan" is the same layout's first name).
  if (templ != "macpherson_multilink" && templ != "sedan")
    root.fail("template", "expected 'macpherson_multilink' (MacPherson front, multi-link rear; also spelled 'sedan'), got '" + templ + "'");
  spec.name = templ;
  {
    Section body = root.child("body");
    io::read_body_dimensions(body, spec.body);
  }
  {
    Section c = root.child("chassis");
    c.required("mass", spec.chassis.mass, Range::positive());
    std::vector<double> v;
    c.required("cg", v, 3, Range::closed(-3.0, 3.0));
    spec.chassis.cg = {v[0], v[1], v[2]};
    c.required("inertia", v, 3, Range::positive());
    spec.chassis.inertia = {v[0], v[1], v[2]};
    c.finish();
    const double half_wb = spec.body.wheelbase / 2.0;
    if (std::abs(spec.chassis.cg.x()) >= half_wb)
      c.fail("cg", "the centre of gravity must lie between the axles (|x| < wheelbase/2 = " + std::to_string(half_wb) + " m)");
    const auto& I = spec.chassis.inertia;
    if (I.x() > I.y() + I.z() || I.y() > I.x() + I.z() || I.z() > I.x() + I.y())
      c.fail("inertia", "principal moments of inertia must satisfy the triangle inequality (e.g. Izz <= Ixx + Iyy)");
  }
  read_axle(root, "front_suspension", spec.front, true);
  read_axle(root, "rear_suspension", spec.rear, false);
  spec.front.x = spec.body.wheelbase / 2.0;
  spec.rear.x = -spec.body.wheelbase / 2.0;
  {
    Section st = root.child("steering");
    st.required("rack_per_steering_rad", spec.steering.rack_per_steering_rad, Range{0.001, 0.05, true, true});
    st.required("max_rack_travel", spec.steering.max_rack_travel, Range{0.01, 0.2, true, true});
    // Optional: omitted means a rigid steering system (docs/vehicle.md).
    st.optional("column_stiffness", spec.steering.column_stiffness, Range{0.0, 1.0e6, true, true});
    st.finish();
    spec.tables.rack_max = spec.steering.max_rack_travel;
  }
  {
    Section t = root.child("tire");
    t.required_path("file", spec.tire_file, true);
    t.optional("measured_friction", spec.measured_friction, Range{0.1, 2.0, true, true});
    t.finish();
    spec.tire = vehicle::tire::load_coefficients(spec.tire_file);
  }
  {
    Section d = root.child_or_empty("drive");
    d.optional("speed_gain", spec.drive.speed_gain, Range::non_negative());
    d.optional("integral_gain", spec.drive.integral_gain, Range::non_negative());
    d.optional("max_torque", spec.drive.max_torque, Range::positive());
    d.finish();
  }
  {
    Section d = root.child_or_empty("driver");
    d.optional("max_steering_wheel_angle", spec.driver.max_steering_wheel_angle, Range{0.0, 10.0, false, true});
    d.optional("steering_rate_limit", spec.driver.steering_rate_limit, Range::positive());
    d.finish();
  }
  {
    Section i = root.child_or_empty("integrator");
    i.optional("max_step", spec.integrator.max_step, Range{1e-5, 0.01, true, true});
    i.optional_enum("method", spec.integrator.method, {{"rk2", vehicle::RungeKutta::rk2}, {"rk3", vehicle::RungeKutta::rk3}, {"rk4", vehicle::RungeKutta::rk4}});
    i.finish();
  }
  root.finish();

  // The hardpoints must assemble over the whole travel and rack range.
  const double depth = spec.body.reference_height;
  for (int corner = 0; corner < 4; corner += 2) {
    const vehicle::AxleSpec& a = corner == 0 ? spec.front : spec.rear;
    try {
      (void)vehicle::suspension::KinematicsTable::solve_remembered(vehicle::corner_geometry(spec, corner, depth), spec.tables);
    } catch (const vehicle::suspension::GeometryError& e) {
      throw base::InputError(spec.file.string(), a.key + ".hardpoints",
                             std::string("impossible suspension geometry: ") + e.what() +
                                 "; the hardpoints must assemble for wheel travel " +
                                 std::to_string(spec.tables.travel_min * 1000.0) + " to " +
                                 std::to_string(spec.tables.travel_max * 1000.0) + " mm");
    }
  }
  if (!(spec.tire.UNLOADED_RADIUS > depth))
    throw base::InputError(spec.tire_file.string(), "[DIMENSION] UNLOADED_RADIUS",
                           "the unloaded radius must exceed the hub height body.reference_height = " + std::to_string(depth) + " m");
  return spec;
}

vehicle::VehicleSpec load_vehicle_spec(const std::filesystem::path& path) {
  io::YamlDocument doc = io::YamlDocument::load(path);
  return read_vehicle_spec(doc);
}

vehicle::VehicleSpec parse_vehicle_spec(const std::string& yaml_text, const std::string& display_name,
                               const std::filesystem::path& directory) {
  io::YamlDocument doc =
      io::YamlDocument::from_node(YAML::Load(yaml_text), display_name, directory);
  return read_vehicle_spec(doc);
}

}  // namespace overtake::vehicle_io
