// Driver: who turns the steering wheel (internal). Discrete: updated once per exchange step,
// held over the step.
//
// fixed_steering  the steering wheel held at one angle (the reference study)
// ramp_steer      the angle ramps at a constant rate from `ramp_start` on (ISO 4138's
//                 constant-speed ramp steer), up to the spec's maximum angle
// lane_keeping    path following along the lane centre line
// lane_change     path following along a lane-change path (out of the lane and back)
//
// Path following, single-point preview (MacAdam 1981 in its simplest form): the driver looks
// T_p ahead along the current course, sees the lateral error e of that point from the path and
// asks for the curvature of the arc that reaches it, kappa = 2 e / (u T_p)^2; the road-wheel
// angle is the Ackermann angle L kappa, the steering-wheel angle that times the overall
// steering ratio. The command reaches the rack after the reaction delay (a delay line, a ring
// buffer sized at construction), rate-limited and clamped.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "overtake/base/scenario.hpp"

namespace overtake::vehicle::detail {

/// The path's lateral position y(x) [m] along the road (ground x [m]): the lane centre, moved
/// out and back by a lane change. Exact in closed form; allocates nothing.
class DriverPath {
 public:
  DriverPath() = default;
  /// `x0` and `speed`: the car's initial ground x [m] and speed [m/s] (times become positions).
  DriverPath(const base::DriverOptions& options, double lane_centre_y, double x0, double speed);
  double y(double x) const;
  /// Curvature of the path [1/m] at x, + turning left.
  double curvature(double x) const;
  double lane_centre_y() const { return lane_y_; }

 private:
  double lane_y_ = 0.0;
  double offset_ = 0.0;
  double out_x_ = 0.0, back_x_ = 0.0, length_ = 1.0;
  bool changes_ = false, returns_ = false;
};

class Driver {
 public:
  Driver(const base::DriverOptions& options, double lane_centre_y, double x0, double speed, double exchange_step,
         double wheelbase, double overall_ratio, double max_angle, double rate_limit);

  /// Steering-wheel angle [rad] for the step from time t [s], from the ground position x, y [m],
  /// course angle (yaw + side-slip) [rad] and speed [m/s].
  double update(double t, double x, double y, double course, double speed, double dt);
  double current() const { return applied_; }
  const DriverPath& path() const { return path_; }

  std::size_t state_size() const { return delay_.size() + 3; }
  void save(std::span<double> out) const;
  void load(std::span<const double> in);

 private:
  base::DriverOptions options_;
  DriverPath path_;
  double wheelbase_;
  double ratio_;
  double max_angle_;
  double rate_limit_;
  std::vector<double> delay_;  ///< commands issued, oldest at head_
  std::size_t head_ = 0;
  double applied_ = 0.0;
};

}  // namespace overtake::vehicle::detail
