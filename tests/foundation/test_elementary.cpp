// numerics::atan and numerics::sin_cos against the C library over their whole range: the vehicle
// model's right-hand side and the runtime's car geometry use them in place of std::atan, std::sin
// and std::cos, so they must agree to rounding (at most one unit in the last place).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "overtake/base/elementary.hpp"

namespace numerics = overtake::numerics;

namespace {
/// Distance in units in the last place between two finite doubles of the same sign.
double ulps(double a, double b) {
  if (a == b) return 0.0;
  return std::abs(a - b) / (std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b));
}
}  // namespace

TEST(Elementary, AtanWithinOneUlpOfTheLibraryEverywhere) {
  double worst_ulps = 0.0, worst_relative = 0.0;
  auto check = [&](double x) {
    const double a = numerics::atan(x), b = std::atan(x);
    worst_ulps = std::max(worst_ulps, ulps(a, b));
    if (b != 0.0) worst_relative = std::max(worst_relative, std::abs(a - b) / std::abs(b));
    ASSERT_EQ(std::signbit(a), std::signbit(b)) << x;
  };
  // Dense over the slip and shape-factor range (all three reduction intervals, both signs) ...
  for (double x = -20.0; x <= 20.0; x += 1e-5) check(x);
  // ... and log-uniform over 1e-30 .. 1e30.
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0);
  for (int i = 0; i < 1000000; ++i) {
    const double x = std::pow(10.0, exponent(random));
    check(x);
    check(-x);
  }
  EXPECT_LE(worst_ulps, 1.0);
  EXPECT_LE(worst_relative, 2.3e-16);
  std::printf("numerics::atan: max %.2f ulp, max relative error %.3g\n", worst_ulps, worst_relative);
  EXPECT_EQ(numerics::atan(std::numeric_limits<double>::infinity()), std::atan(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(numerics::atan(-std::numeric_limits<double>::infinity()), -std::atan(std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(std::isnan(numerics::atan(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::signbit(numerics::atan(-0.0)));
}

TEST(Elementary, SinCosWithinOneUlpOfTheLibrary) {
  double worst = 0.0;
  for (double x = -1.0; x <= 1.0; x += 1e-6) {  // both series below 0.5, the library beyond
    double s, c;
    numerics::sin_cos(x, s, c);
    worst = std::max({worst, ulps(s, std::sin(x)), ulps(c, std::cos(x)), ulps(numerics::sin(x), std::sin(x)),
                      ulps(numerics::cos(x), std::cos(x))});
  }
  EXPECT_LE(worst, 1.0);
  std::printf("numerics::sin_cos: max %.2f ulp\n", worst);
}
