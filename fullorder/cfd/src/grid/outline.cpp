#include "overtake/cfd/outline.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"

namespace overtake::cfd {

namespace {
double signed_area(const std::vector<Eigen::Vector2d>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}
}  // namespace

Outline::Outline(std::vector<Eigen::Vector2d> vertices) : vertices_(std::move(vertices)) {
  OVERTAKE_CHECK(vertices_.size() >= 3, "an outline needs at least 3 vertices");
  if (signed_area(vertices_) < 0.0) std::reverse(vertices_.begin(), vertices_.end());
  lower_ = upper_ = vertices_.front();
  for (const auto& p : vertices_) {
    lower_ = lower_.cwiseMin(p);
    upper_ = upper_.cwiseMax(p);
  }
}

std::vector<Eigen::Vector2d> Outline::stations(std::size_t n) const {
  const auto& v = vertices_;
  std::size_t start = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i].x() > v[start].x()) start = i;
  std::vector<double> s{0.0};
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t k = 0; k <= v.size(); ++k) pts.push_back(v[(start + k) % v.size()]);
  for (std::size_t k = 1; k < pts.size(); ++k) s.push_back(s.back() + (pts[k] - pts[k - 1]).norm());
  std::vector<Eigen::Vector2d> out;
  out.reserve(n);
  std::size_t seg = 1;
  for (std::size_t m = 0; m < n; ++m) {
    const double target = s.back() * static_cast<double>(m) / static_cast<double>(n);
    while (seg + 1 < s.size() && s[seg] < target) ++seg;
    const double f = (target - s[seg - 1]) / std::max(1e-12, s[seg] - s[seg - 1]);
    out.push_back(pts[seg - 1] + f * (pts[seg] - pts[seg - 1]));
  }
  return out;
}

Outline Outline::load(const std::filesystem::path& file) {
  std::istringstream in(base::read_input_file(file, "outline file"));
  std::vector<Eigen::Vector2d> v;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    double x = 0.0, y = 0.0;
    std::string rest;
    if (!(s >> x >> y) || (s >> rest) || !std::isfinite(x) || !std::isfinite(y))
      throw base::InputError(file.string(), "line " + std::to_string(number), "expected two finite numbers 'x,y' [m]");
    v.emplace_back(x, y);
  }
  if (v.size() >= 2 && (v.front() - v.back()).norm() < 1e-12) v.pop_back();
  if (v.size() < 3) throw base::InputError(file.string(), "", "an outline needs at least 3 points, found " + std::to_string(v.size()));
  const Outline o(std::move(v));
  if (o.area() <= 0.0) throw base::InputError(file.string(), "", "the outline encloses no area");
  return o;
}

Outline Outline::circle(double diameter, std::size_t n) {
  std::vector<Eigen::Vector2d> v;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    v.emplace_back(0.5 * diameter * std::cos(a), 0.5 * diameter * std::sin(a));
  }
  return Outline(std::move(v));
}

double Outline::area() const { return signed_area(vertices_); }

Eigen::Vector2d Outline::centroid() const {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const auto& p = vertices_[i];
    const auto& q = vertices_[(i + 1) % vertices_.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    c += (p + q) * cross;
  }
  return c / (6.0 * area());
}

double Outline::polar_moment() const {
  double ixx = 0.0, iyy = 0.0;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const auto& p = vertices_[i];
    const auto& q = vertices_[(i + 1) % vertices_.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    ixx += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cross;
    iyy += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cross;
  }
  return (ixx + iyy) / 12.0;
}

double Outline::radius() const {
  double r = 0.0;
  for (const auto& p : vertices_) r = std::max(r, p.norm());
  return r;
}

bool Outline::contains(const Eigen::Vector2d& p) const {
  bool inside = false;
  for (std::size_t i = 0, j = vertices_.size() - 1; i < vertices_.size(); j = i++) {
    const auto& a = vertices_[i];
    const auto& b = vertices_[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double Outline::signed_distance(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[(i + 1) % vertices_.size()];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).squaredNorm());
  }
  const double d = std::sqrt(best);
  return contains(p) ? -d : d;
}

double wall_area_fraction(double d, double a, double b) {
  if (a > b) std::swap(a, b);
  const double s = -d;  // depth of the centre inside the body
  const double half = 0.5 * (a + b);
  if (s <= -half) return 0.0;
  if (s >= half) return 1.0;
  if (a <= 1e-12 * b) return std::clamp(0.5 + s / b, 0.0, 1.0);
  const double inner = 0.5 * (b - a);
  if (s <= -inner) return (half + s) * (half + s) / (2.0 * a * b);
  if (s >= inner) return 1.0 - (half - s) * (half - s) / (2.0 * a * b);
  return 0.5 + s / b;
}

}  // namespace overtake::cfd
