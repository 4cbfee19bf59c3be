// The spec's geometry as the kinematics solver takes it (spec.hpp).
#include "overtake/vehicle/spec.hpp"

namespace overtake::vehicle {

suspension::CornerGeometry corner_geometry(const VehicleSpec& spec, int corner, double contact_depth) {
  const AxleSpec& a = corner < 2 ? spec.front : spec.rear;
  const double side = (corner % 2 == 0) ? 1.0 : -1.0;
  const Eigen::Vector3d wc(a.x, side * a.half_track, 0.0);
  auto place = [&](const Eigen::Vector3d& rel) { return Eigen::Vector3d(wc.x() + rel.x(), wc.y() + side * rel.y(), wc.z() + rel.z()); };
  suspension::CornerGeometry g;
  g.kind = a.kind;
  g.wheel_centre = wc;
  for (const auto& l : a.links) g.links.push_back({l.name, place(l.chassis), place(l.carrier), l.steered});
  if (a.strut) g.strut = suspension::StrutGuide{place(a.strut->top_mount), place(a.strut->carrier_point)};
  g.spring_chassis = place(a.spring_chassis);
  g.spring_carrier = place(a.spring_carrier);
  g.damper_chassis = place(a.damper_chassis);
  g.damper_carrier = place(a.damper_carrier);
  g.contact_depth = contact_depth;
  return g;
}

}  // namespace overtake::vehicle
