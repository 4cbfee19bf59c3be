// One car's time series, one entry per exchange step: the hand-off between the full-order
// datasets, the runtime's studies and the verification (loads as base/conventions.hpp states
// them: body axes, about the reference point; drag D = -Fx).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace overtake::base {

struct CarSeries {
  std::string car;                   ///< the car's name in the scenario
  std::vector<double> t;             ///< [s]
  std::vector<double> xl;            ///< X/L of the pair, cars[1] relative to cars[0] [-]
  std::vector<double> drag;          ///< D = -Fx [N]
  std::vector<double> side;          ///< Fy, to the left [N]
  std::vector<double> lift;          ///< Fz, up [N]
  std::vector<double> roll_moment;   ///< Mx, left side up [N m]
  std::vector<double> pitch_moment;  ///< My, nose down [N m]
  std::vector<double> yaw_moment;    ///< Mz, nose left [N m]
  std::vector<double> yaw;           ///< yaw angle [rad]
  std::vector<double> lateral;       ///< lateral displacement y - y0 [m]
  std::size_t size() const { return t.size(); }
};

/// The series of a CarSeries with their names and units, in order: the one definition every
/// writer and reader of car series uses.
struct CarSeriesColumn {
  const char* name;
  const char* unit;
  std::vector<double> CarSeries::*values;
};
inline constexpr std::array<CarSeriesColumn, 10> kCarSeriesColumns = {{
    {"t", "s", &CarSeries::t},
    {"X_over_L", "-", &CarSeries::xl},
    {"drag", "N", &CarSeries::drag},
    {"side_force", "N", &CarSeries::side},
    {"lift", "N", &CarSeries::lift},
    {"roll_moment", "N m", &CarSeries::roll_moment},
    {"pitch_moment", "N m", &CarSeries::pitch_moment},
    {"yaw_moment", "N m", &CarSeries::yaw_moment},
    {"yaw", "rad", &CarSeries::yaw},
    {"lateral_displacement", "m", &CarSeries::lateral},
}};

/// The entries of `s` with from <= t, yaw in degrees instead of radians (what the plots show).
CarSeries plotted(const CarSeries& s, double from);

}  // namespace overtake::base
