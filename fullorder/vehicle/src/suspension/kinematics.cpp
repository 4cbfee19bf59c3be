// Carrier pose from hardpoint constraints (see kinematics.hpp), Newton's method with a
// finite-difference Jacobian, continuation from the design pose outward in travel.
//
//   unknowns   q = (p, theta): carrier translation [m] and rotation vector [rad] from design
//   carrier point x(q) = c0 + p + R(theta) (x0 - c0), R by Rodrigues' formula
//   equations  |x_i(q) - y_i(rack)| - L_i = 0     (distance links, L_i at design)
//              e_k(q) . (T - a(q)) = 0, k = 1, 2  (strut: top mount T on the carrier axis)
//              p_z - s = 0                        (travel)
#include "overtake/vehicle/suspension/kinematics.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <type_traits>

namespace overtake::vehicle::suspension {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d rotation(const Vec3& theta) {
  const double angle = theta.norm();
  if (angle < 1e-14) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
}

struct Problem {
  const CornerGeometry& g;
  std::vector<double> lengths;
  Vec3 strut_e1, strut_e2;  // carrier-fixed directions normal to the strut axis (design)

  explicit Problem(const CornerGeometry& geometry) : g(geometry) {
    for (const auto& link : g.links) lengths.push_back((link.carrier - link.chassis).norm());
    if (g.strut) {
      const Vec3 axis = (g.strut->top_mount - g.strut->carrier_point).normalized();
      Vec3 any = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      strut_e1 = axis.cross(any).normalized();
      strut_e2 = axis.cross(strut_e1);
    }
  }

  Vec3 point(const Vec6& q, const Eigen::Matrix3d& R, const Vec3& x0) const {
    return g.wheel_centre + q.head<3>() + R * (x0 - g.wheel_centre);
  }

  Vec6 residual(const Vec6& q, double s, double rack) const {
    const Eigen::Matrix3d R = rotation(q.tail<3>());
    Vec6 r;
    int k = 0;
    for (std::size_t i = 0; i < g.links.size(); ++i) {
      Vec3 chassis = g.links[i].chassis;
      if (g.links[i].steered) chassis.y() += rack;
      r(k++) = (point(q, R, g.links[i].carrier) - chassis).norm() - lengths[i];
    }
    if (g.strut) {
      const Vec3 d = g.strut->top_mount - point(q, R, g.strut->carrier_point);
      r(k++) = (R * strut_e1).dot(d);
      r(k++) = (R * strut_e2).dot(d);
    }
    r(k) = q(2) - s;
    return r;
  }

  /// Newton from `q` (in/out); false when it does not converge or the Jacobian is singular.
  bool solve(Vec6& q, double s, double rack, std::string& why) const {
    for (int it = 0; it < 40; ++it) {
      const Vec6 r = residual(q, s, rack);
      if (r.lpNorm<Eigen::Infinity>() < 1e-12) return true;
      Mat6 J;
      const double h = 1e-7;
      for (int j = 0; j < 6; ++j) {
        Vec6 qp = q, qm = q;
        qp(j) += h;
        qm(j) -= h;
        J.col(j) = (residual(qp, s, rack) - residual(qm, s, rack)) / (2.0 * h);
      }
      Eigen::FullPivLU<Mat6> lu(J);
      lu.setThreshold(1e-9);
      if (lu.rank() < 6) {
        why = "the constraint Jacobian is singular (links parallel, coincident or not independent)";
        return false;
      }
      Vec6 dq = lu.solve(-r);
      const double step = dq.lpNorm<Eigen::Infinity>();
      if (step > 0.05) dq *= 0.05 / step;  // damped: never jump across a branch
      q += dq;
    }
    why = "Newton's method did not converge (a link cannot reach: the travel is not attainable)";
    return false;
  }
};

std::string at_travel(double s, double rack) {
  std::ostringstream o;
  o << "at wheel travel " << s * 1000.0 << " mm";
  if (rack != 0.0) o << ", rack travel " << rack * 1000.0 << " mm";
  return o.str();
}

bool same_link(const DistanceLink& a, const DistanceLink& b) {
  return a.name == b.name && a.chassis == b.chassis && a.carrier == b.carrier && a.steered == b.steered;
}

// Every input of solve(), compared exactly: equal inputs give the same table bit for bit.
bool same_corner(const CornerGeometry& a, const CornerGeometry& b) {
  if (a.kind != b.kind || a.wheel_centre != b.wheel_centre || a.links.size() != b.links.size() || a.strut.has_value() != b.strut.has_value() ||
      a.spring_chassis != b.spring_chassis || a.spring_carrier != b.spring_carrier || a.damper_chassis != b.damper_chassis ||
      a.damper_carrier != b.damper_carrier || a.contact_depth != b.contact_depth)
    return false;
  if (a.strut && (a.strut->top_mount != b.strut->top_mount || a.strut->carrier_point != b.strut->carrier_point)) return false;
  return std::equal(a.links.begin(), a.links.end(), b.links.begin(), same_link);
}

bool same_options(const TableOptions& a, const TableOptions& b) {
  return a.travel_min == b.travel_min && a.travel_max == b.travel_max && a.travel_nodes == b.travel_nodes && a.rack_max == b.rack_max &&
         a.rack_nodes == b.rack_nodes;
}

}  // namespace

KinematicsTable KinematicsTable::solve_remembered(const CornerGeometry& g, const TableOptions& o) {
  struct Entry {
    CornerGeometry geometry;
    TableOptions options;
    KinematicsTable table;
  };
  static std::mutex mutex;
  static std::vector<Entry> entries;  // the corners of the vehicles built so far, newest last
  constexpr std::size_t kMaxEntries = 32;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const Entry& e : entries)
      if (same_options(e.options, o) && same_corner(e.geometry, g)) return e.table;
  }
  KinematicsTable t = solve(g, o);  // outside the lock: threads building other vehicles go on
  const std::lock_guard<std::mutex> lock(mutex);
  if (entries.size() >= kMaxEntries) entries.erase(entries.begin());
  entries.push_back({g, o, t});
  return t;
}

KinematicsTable KinematicsTable::solve(const CornerGeometry& g, const TableOptions& o) {
  const std::size_t expected = g.strut ? 3u : 5u;
  if (g.links.size() != expected)
    throw GeometryError("needs " + std::to_string(expected) + " distance links, has " + std::to_string(g.links.size()));
  for (const auto& link : g.links)
    if ((link.carrier - link.chassis).norm() < 0.01)
      throw GeometryError("link '" + link.name + "' is shorter than 10 mm (its two hardpoints coincide)");
  if (g.strut && (g.strut->top_mount - g.strut->carrier_point).norm() < 0.05)
    throw GeometryError("strut top mount and lower strut point are closer than 50 mm");
  if ((g.spring_chassis - g.spring_carrier).norm() < 0.01 || (g.damper_chassis - g.damper_carrier).norm() < 0.01)
    throw GeometryError("spring or damper hardpoints coincide");
  if (!(o.travel_max > 0.0 && o.travel_min < 0.0 && o.travel_nodes >= 5 && o.travel_nodes % 2 == 1))
    throw GeometryError("table options need travel_min < 0 < travel_max and an odd node count >= 5");

  const Problem problem(g);
  KinematicsTable t;
  t.ns_ = o.travel_nodes;
  t.ds_ = (o.travel_max - o.travel_min) / (o.travel_nodes - 1);
  t.s0_ = o.travel_min;
  const int mid = (o.travel_nodes - 1) / 2;
  std::vector<Vec6> poses(static_cast<std::size_t>(t.ns_), Vec6::Zero());
  std::string why;
  {
    // The design pose satisfies the constraints by construction; check it is not singular.
    Vec6 q = Vec6::Zero();
    if (!problem.solve(q, 0.0, 0.0, why)) throw GeometryError(why + " at the design position");
  }
  for (int dir : {+1, -1}) {
    Vec6 q = Vec6::Zero();
    for (int i = mid; i >= 0 && i < t.ns_; i += dir) {
      const double s = t.s0_ + t.ds_ * i;
      // Sub-steps between nodes keep Newton on the assembly branch of the design pose.
      Vec6 guess = q;
      for (int sub = 1; sub <= 4 && i != mid; ++sub) {
        const double ss = t.s0_ + t.ds_ * (i - dir) + dir * t.ds_ * sub / 4.0;
        if (!problem.solve(guess, ss, 0.0, why)) throw GeometryError(why + " " + at_travel(ss, 0.0));
      }
      if (!problem.solve(guess, s, 0.0, why)) throw GeometryError(why + " " + at_travel(s, 0.0));
      q = guess;
      poses[static_cast<std::size_t>(i)] = q;
    }
  }

  // Quantities at each node, then derivatives by central differences on the grid.
  const Vec3 contact0 = g.wheel_centre - Vec3(0.0, 0.0, g.contact_depth);
  std::vector<Vec3> wc(poses.size()), cp(poses.size());
  std::vector<double> toe(poses.size()), camber(poses.size()), ls(poses.size()), ld(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Matrix3d R = rotation(poses[i].tail<3>());
    wc[i] = g.wheel_centre + poses[i].head<3>();
    cp[i] = problem.point(poses[i], R, contact0);
    const Vec3 axis = R * Vec3::UnitY();
    toe[i] = std::atan2(-axis.x(), axis.y());
    camber[i] = std::asin(std::clamp(axis.z(), -1.0, 1.0));
    ls[i] = (problem.point(poses[i], R, g.spring_carrier) - g.spring_chassis).norm();
    ld[i] = (problem.point(poses[i], R, g.damper_carrier) - g.damper_chassis).norm();
  }
  auto diff = [&](const auto& v, std::size_t i) {
    using T = std::decay_t<decltype(v[0])>;
    const std::size_t n = v.size();
    if (i == 0) return T((v[1] - v[0]) / t.ds_);
    if (i + 1 == n) return T((v[n - 1] - v[n - 2]) / t.ds_);
    return T((v[i + 1] - v[i - 1]) / (2.0 * t.ds_));
  };
  std::vector<Vec3> dwc(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) dwc[i] = diff(wc, i);
  t.rows_.resize(poses.size() * kRow);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    double* r = &t.rows_[i * kRow];
    const Vec3 ddwc = diff(dwc, i);
    const Vec3 dcp = diff(cp, i);
    for (int k = 0; k < 3; ++k) {
      r[k] = wc[i](k);
      r[3 + k] = dwc[i](k);
      r[6 + k] = ddwc(k);
      r[9 + k] = cp[i](k);
      r[12 + k] = dcp(k);
    }
    r[15] = toe[i];
    r[16] = camber[i];
    r[17] = ls[i];
    r[18] = diff(ls, i);
    r[19] = ld[i];
    r[20] = diff(ld, i);
  }
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!(std::abs(dwc[i].z() - 1.0) < 1e-6) || !(std::abs(t.rows_[i * kRow + 18]) > 1e-3))
      throw GeometryError("the spring does not move with the wheel " + at_travel(t.s0_ + t.ds_ * static_cast<double>(i), 0.0) +
                          " (motion ratio below 0.001)");

  // Steering: rack sweep at s = 0.
  const bool steered = std::any_of(g.links.begin(), g.links.end(), [](const DistanceLink& l) { return l.steered; });
  if (steered) {
    if (!(o.rack_max > 0.0 && o.rack_nodes >= 3 && o.rack_nodes % 2 == 1))
      throw GeometryError("rack table needs rack_max > 0 and an odd node count >= 3");
    t.dr_ = 2.0 * o.rack_max / (o.rack_nodes - 1);
    t.r0_ = -o.rack_max;
    t.steer_.assign(static_cast<std::size_t>(o.rack_nodes), 0.0);
    std::vector<Vec3> rack_contact(static_cast<std::size_t>(o.rack_nodes), Vec3::Zero());
    const int rmid = (o.rack_nodes - 1) / 2;
    for (int dir : {+1, -1}) {
      Vec6 q = poses[static_cast<std::size_t>(mid)];
      for (int i = rmid; i >= 0 && i < o.rack_nodes; i += dir) {
        const double rack = t.r0_ + t.dr_ * i;
        for (int sub = 1; sub <= 4 && i != rmid; ++sub) {
          const double rr = t.r0_ + t.dr_ * (i - dir) + dir * t.dr_ * sub / 4.0;
          if (!problem.solve(q, 0.0, rr, why)) throw GeometryError(why + " " + at_travel(0.0, rr));
        }
        if (!problem.solve(q, 0.0, rack, why)) throw GeometryError(why + " " + at_travel(0.0, rack));
        const Eigen::Matrix3d R = rotation(q.tail<3>());
        const Vec3 axis = R * Vec3::UnitY();
        t.steer_[static_cast<std::size_t>(i)] = std::atan2(-axis.x(), axis.y()) - toe[static_cast<std::size_t>(mid)];
        rack_contact[static_cast<std::size_t>(i)] = problem.point(q, R, contact0);
      }
    }
    // Levers by central differences over the rack nodes (one-sided at the ends).
    const auto n = static_cast<std::size_t>(o.rack_nodes);
    t.lever_.assign(4 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
      const double h = t.dr_ * static_cast<double>(b - a);
      const Vec3 dp = (rack_contact[b] - rack_contact[a]) / h;
      for (int k = 0; k < 3; ++k) t.lever_[4 * i + static_cast<std::size_t>(k)] = dp(k);
      t.lever_[4 * i + 3] = (t.steer_[b] - t.steer_[a]) / h;
    }
  }
  return t;
}

void KinematicsTable::at(double s, CornerState& out) const {
  double x = (s - s0_) / ds_;
  // A non-finite travel (a diverged state) must not reach the cast below (undefined behaviour):
  // it propagates as NaN through the interpolation weight instead, for the caller's checks.
  const bool finite = std::isfinite(x);
  x = finite ? std::clamp(x, 0.0, static_cast<double>(ns_ - 1)) : 0.0;
  int i = static_cast<int>(x);
  if (i >= ns_ - 1) i = ns_ - 2;
  const double w = finite ? x - i : std::numeric_limits<double>::quiet_NaN();
  const double* a = &rows_[static_cast<std::size_t>(i) * kRow];
  const double* b = a + kRow;
  double r[kRow];
  for (int k = 0; k < kRow; ++k) r[k] = a[k] + w * (b[k] - a[k]);
  out.wheel_centre = Eigen::Vector3d(r[0], r[1], r[2]);
  out.d_wheel_centre = Eigen::Vector3d(r[3], r[4], r[5]);
  out.dd_wheel_centre = Eigen::Vector3d(r[6], r[7], r[8]);
  out.contact = Eigen::Vector3d(r[9], r[10], r[11]);
  out.d_contact = Eigen::Vector3d(r[12], r[13], r[14]);
  out.toe = r[15];
  out.camber = r[16];
  out.spring_length = r[17];
  out.d_spring_length = r[18];
  out.damper_length = r[19];
  out.d_damper_length = r[20];
}

double KinematicsTable::steer(double rack) const {
  if (steer_.empty()) return 0.0;
  const int n = static_cast<int>(steer_.size());
  double x = std::clamp((rack - r0_) / dr_, 0.0, static_cast<double>(n - 1));
  int i = static_cast<int>(x);
  if (i >= n - 1) i = n - 2;
  const double w = x - i;
  const auto k = static_cast<std::size_t>(i);
  return steer_[k] + w * (steer_[k + 1] - steer_[k]);
}

void KinematicsTable::rack_lever(double rack, Eigen::Vector3d& d_contact, double& d_steer) const {
  if (steer_.empty()) {
    d_contact.setZero();
    d_steer = 0.0;
    return;
  }
  const int n = static_cast<int>(steer_.size());
  double x = std::clamp((rack - r0_) / dr_, 0.0, static_cast<double>(n - 1));
  int i = static_cast<int>(x);
  if (i >= n - 1) i = n - 2;
  const double w = x - i;
  const double* a = &lever_[4 * static_cast<std::size_t>(i)];
  const double* b = a + 4;
  d_contact = Eigen::Vector3d(a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2]));
  d_steer = a[3] + w * (b[3] - a[3]);
}

}  // namespace overtake::vehicle::suspension
