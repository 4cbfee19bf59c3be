// Elementary functions for the hot loops (the vehicle model's right-hand side, the runtime's
// geometry of the cars), inlined and cheaper than the C library's general versions, at double
// precision (no change of the physics beyond rounding).
//
// The right-hand side is evaluated 3000 times per simulated second per car and calls atan about
// 36 times, sin/cos about 20 times per evaluation (tires and wheel orientation); the library calls
// were a sixth of its instructions (callgrind, docs/vehicle.md). The functions below return the
// correctly rounded value or a neighbour: tests/foundation/test_elementary.cpp measures the maximum
// error against the library over the whole range.
#pragma once

#include <cmath>

namespace overtake::numerics {

/// Arc tangent [rad] of x, in (-pi/2, pi/2), to double precision: relative error <= 2.2e-16
/// (measured against std::atan in the test: at most one unit in the last place).
///
/// The Cephes algorithm (S. L. Moshier, Methods and Programs for Mathematical Functions, Ellis
/// Horwood 1989, section 7.2; Cephes library atan.c): range reduction of |x| to [0, 0.66] by
/// atan(x) = pi/2 - atan(1/x) for |x| > tan(3 pi/8) and atan(x) = pi/4 + atan((x - 1)/(x + 1))
/// for 0.66 < |x| <= tan(3 pi/8), then the minimax rational form
///   atan(t) = t + t^3 P(t^2) / Q(t^2),  P of degree 4, Q of degree 5 (monic),
/// whose peak relative error on [0, 0.66] is 2.6e-18, far below rounding. The constant
/// kMoreBits = pi/2 - fl(pi/2) restores the bits of pi/2 (and half of them for pi/4) that the
/// double-precision constant lacks. About 25 instructions and one or two divisions, against
/// about 60 for glibc's atan (callgrind). NaN gives NaN, +-inf gives +-pi/2.
inline double atan(double x) {
  constexpr double P0 = -8.750608600031904122785e-1, P1 = -1.615753718733365076637e1,
                   P2 = -7.500855792314704667340e1, P3 = -1.228866684490136173410e2,
                   P4 = -6.485021904942025371773e1;
  constexpr double Q0 = 2.485846490142306297962e1, Q1 = 1.650270098316988542046e2,
                   Q2 = 4.328810604912902668951e2, Q3 = 4.853903996359136964868e2,
                   Q4 = 1.945506571482613964425e2;
  constexpr double kTan3PiOver8 = 2.41421356237309504880;  // 1 + sqrt(2)
  constexpr double kPiOver2 = 1.57079632679489661923, kPiOver4 = 7.85398163397448309616e-1;
  constexpr double kMoreBits = 6.123233995736765886130e-17;
  const double a = std::abs(x);
  double t = a, base = 0.0, more = 0.0;
  if (a > kTan3PiOver8) {
    t = -1.0 / a;
    base = kPiOver2;
    more = kMoreBits;
  } else if (a > 0.66) {
    t = (a - 1.0) / (a + 1.0);
    base = kPiOver4;
    more = 0.5 * kMoreBits;
  }
  const double z = t * t;
  const double p = ((((P0 * z + P1) * z + P2) * z + P3) * z + P4) * z;
  const double q = ((((z + Q0) * z + Q1) * z + Q2) * z + Q3) * z + Q4;
  const double r = base + ((t * (p / q) + t) + more);
  return std::copysign(r, x);
}

/// sin and cos of x [rad]. For |x| <= 0.5 (roll, pitch, toe, camber, road-wheel and slip angles
/// in any drivable state; the Magic Formula's C atan(...) at moderate slip) Taylor series, whose
/// truncation error is far below the rounding of the result: to x^15 / x^16 for |x| <= 0.5 (next
/// term < 5e-20 relative) and to x^9 / x^10 for |x| <= 1/8 (next term < 2e-17 relative). The
/// library's values to an ulp (tested), without its general range reduction. Beyond 0.5,
/// std::sin and std::cos.
inline double sin_series(double x, double x2) {
  if (x2 <= 1.0 / 64)
    return x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880)))));
  return x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 +
         x2 * (-1.0 / 39916800 + x2 * (1.0 / 6227020800 + x2 * (-1.0 / 1307674368000))))))));
}
inline double cos_series(double x2) {
  if (x2 <= 1.0 / 64)
    return 1.0 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 + x2 * (-1.0 / 3628800)))));
  return 1.0 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 + x2 * (-1.0 / 3628800 +
         x2 * (1.0 / 479001600 + x2 * (-1.0 / 87178291200 + x2 * (1.0 / 20922789888000))))))));
}

inline void sin_cos(double x, double& s, double& c) {
  if (!(std::abs(x) <= 0.5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  const double x2 = x * x;
  s = sin_series(x, x2);
  c = cos_series(x2);
}

/// sin(x) [rad] with the series of sin_cos for |x| <= 0.5, std::sin beyond.
inline double sin(double x) { return std::abs(x) <= 0.5 ? sin_series(x, x * x) : std::sin(x); }

/// cos(x) [rad] with the series of sin_cos for |x| <= 0.5, std::cos beyond.
inline double cos(double x) { return std::abs(x) <= 0.5 ? cos_series(x * x) : std::cos(x); }

}  // namespace overtake::numerics
