#include "overtake/design/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace overtake::design {
namespace {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// A uniform index in [0, n) from the raw output (rejection sampling: no modulo bias).
std::size_t below(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t r = rng();
  while (r >= limit) r = rng();
  return static_cast<std::size_t>(r % n);
}

Points latin_hypercube(int n, int d, std::mt19937_64& rng) {
  Points p(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(d)));
  std::vector<std::size_t> strata(static_cast<std::size_t>(n));
  for (int k = 0; k < d; ++k) {
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    for (std::size_t i = strata.size(); i > 1; --i) std::swap(strata[i - 1], strata[below(rng, i)]);  // Fisher-Yates
    for (int i = 0; i < n; ++i)
      p[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] =
          (static_cast<double>(strata[static_cast<std::size_t>(i)]) + uniform01(rng)) / n;
  }
  return p;
}

}  // namespace

Points maximin_latin_hypercube(int n, int d, std::uint64_t seed, int candidates) {
  if (n < 1 || d < 1 || candidates < 1) throw std::invalid_argument("a design needs n >= 1 points, d >= 1 keys and >= 1 candidate");
  std::mt19937_64 rng(seed);
  Points best;
  double best_distance = -1.0;
  for (int c = 0; c < candidates; ++c) {
    Points p = latin_hypercube(n, d, rng);
    const double m = n > 1 ? min_distance(p) : 0.0;
    if (m > best_distance) {
      best_distance = m;
      best = std::move(p);
    }
  }
  return best;
}

Points uniform_random(int n, int d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Points p(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(d)));
  for (auto& x : p)
    for (double& v : x) v = uniform01(rng);
  return p;
}

double min_distance(const Points& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double s = 0.0;
      for (std::size_t k = 0; k < p[i].size(); ++k) s += (p[i][k] - p[j][k]) * (p[i][k] - p[j][k]);
      best = std::min(best, s);
    }
  return std::sqrt(best);
}

double centred_l2_discrepancy(const Points& p) {
  if (p.empty()) return 0.0;
  const std::size_t n = p.size(), d = p.front().size();
  double a = 1.0;
  for (std::size_t k = 0; k < d; ++k) a *= 13.0 / 12.0;
  double b = 0.0;
  for (const auto& x : p) {
    double prod = 1.0;
    for (std::size_t k = 0; k < d; ++k) {
      const double z = std::fabs(x[k] - 0.5);
      prod *= 1.0 + 0.5 * z - 0.5 * z * z;
    }
    b += prod;
  }
  double c = 0.0;
  for (const auto& x : p)
    for (const auto& y : p) {
      double prod = 1.0;
      for (std::size_t k = 0; k < d; ++k) {
        const double zx = std::fabs(x[k] - 0.5), zy = std::fabs(y[k] - 0.5);
        prod *= 1.0 + 0.5 * zx + 0.5 * zy - 0.5 * std::fabs(x[k] - y[k]);
      }
      c += prod;
    }
  const double nn = static_cast<double>(n);
  return std::sqrt(std::max(0.0, a - 2.0 / nn * b + c / (nn * nn)));
}

}  // namespace overtake::design
