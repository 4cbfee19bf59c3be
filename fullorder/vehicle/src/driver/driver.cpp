#include "driver/driver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "overtake/base/error.hpp"

namespace overtake::vehicle::detail {
namespace {

/// One transition, 0 before xi = 0 and 1 after xi = 1: xi - sin(2 pi xi) / (2 pi), whose second
/// derivative (the path's curvature) is a full sine period, zero at both ends.
double transition(double xi) {
  if (xi <= 0.0) return 0.0;
  if (xi >= 1.0) return 1.0;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return xi - std::sin(two_pi * xi) / two_pi;
}

/// How far beyond the reaction delay the feed-forward reads the path's curvature [s]: about
/// the car's yaw response time.
constexpr double kFeedForwardLead = 0.2;

}  // namespace

DriverPath::DriverPath(const base::DriverOptions& options, double lane_centre_y, double x0, double speed)
    : lane_y_(lane_centre_y) {
  if (options.mode != base::DriverMode::lane_change) return;
  const base::LaneChangeOptions& lc = options.lane_change;
  changes_ = true;
  offset_ = lc.lateral_offset;
  length_ = std::max(1e-3, speed * lc.duration);
  out_x_ = x0 + speed * lc.out_start;
  if (lc.back_start) {
    returns_ = true;
    back_x_ = x0 + speed * *lc.back_start;
  }
}

double DriverPath::curvature(double x) const {
  if (!changes_) return 0.0;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  auto parts = [&](double start, double& slope, double& bend) {
    const double xi = (x - start) / length_;
    if (xi <= 0.0 || xi >= 1.0) return;
    slope += (1.0 - std::cos(two_pi * xi)) / length_;
    bend += two_pi * std::sin(two_pi * xi) / (length_ * length_);
  };
  double slope_out = 0.0, bend_out = 0.0, slope_back = 0.0, bend_back = 0.0;
  parts(out_x_, slope_out, bend_out);
  if (returns_) parts(back_x_, slope_back, bend_back);
  const double slope = offset_ * (slope_out - slope_back), bend = offset_ * (bend_out - bend_back);
  return bend / std::pow(1.0 + slope * slope, 1.5);
}

double DriverPath::y(double x) const {
  if (!changes_) return lane_y_;
  double shift = transition((x - out_x_) / length_);
  if (returns_) shift -= transition((x - back_x_) / length_);
  return lane_y_ + offset_ * shift;
}

Driver::Driver(const base::DriverOptions& options, double lane_centre_y, double x0, double speed, double exchange_step,
               double wheelbase, double overall_ratio, double max_angle, double rate_limit)
    : options_(options), path_(options, lane_centre_y, x0, speed), wheelbase_(wheelbase), ratio_(overall_ratio),
      max_angle_(max_angle), rate_limit_(rate_limit) {
  OVERTAKE_CHECK(exchange_step > 0.0, "driver: exchange step must be positive");
  const auto delay_steps = static_cast<std::size_t>(std::lround(std::max(0.0, options.reaction_delay) / exchange_step));
  delay_.assign(delay_steps + 1, 0.0);
  if (options_.mode == base::DriverMode::fixed_steering || options_.mode == base::DriverMode::ramp_steer) {
    applied_ = std::clamp(options_.steering_wheel_angle_rad, -max_angle_, max_angle_);
    std::fill(delay_.begin(), delay_.end(), applied_);
  }
}

double Driver::update(double t, double x, double y, double course, double speed, double dt) {
  switch (options_.mode) {
    case base::DriverMode::fixed_steering:
      return applied_;
    case base::DriverMode::ramp_steer: {
      // The angle at the middle of the step (a ramp held piecewise constant).
      const double ramp = std::max(0.0, t + 0.5 * dt - options_.ramp_start) * options_.ramp_rate_rad_s;
      applied_ = std::clamp(options_.steering_wheel_angle_rad + ramp, -max_angle_, max_angle_);
      return applied_;
    }
    case base::DriverMode::lane_keeping:
    case base::DriverMode::lane_change:
      break;
  }
  const double preview = std::max(1.0, speed * options_.preview_time);
  const double ahead_x = x + preview * std::cos(course);
  const double error = path_.y(ahead_x) - (y + preview * std::sin(course));
  // Feedback: the arc to the previewed point; feed-forward: the path's own curvature a little
  // ahead, where the car will be once the reaction delay has passed.
  const double ahead_ff = x + speed * (options_.reaction_delay + kFeedForwardLead);
  const double curvature = 2.0 * error / (preview * preview) + path_.curvature(ahead_ff);
  const double command = std::clamp(ratio_ * wheelbase_ * curvature, -max_angle_, max_angle_);
  // Delay line: the oldest entry is the command issued reaction_delay ago.
  delay_[head_] = command;
  head_ = (head_ + 1) % delay_.size();
  const double delayed = delay_[head_];
  const double max_change = rate_limit_ * dt;
  applied_ += std::clamp(delayed - applied_, -max_change, max_change);
  return applied_;
}

void Driver::save(std::span<double> out) const {
  OVERTAKE_CHECK(out.size() == state_size(), "driver: checkpoint size");
  std::copy(delay_.begin(), delay_.end(), out.begin());
  out[delay_.size()] = static_cast<double>(head_);
  out[delay_.size() + 1] = applied_;
  out[delay_.size() + 2] = path_.lane_centre_y();  // the path itself is rebuilt from the options
}

void Driver::load(std::span<const double> in) {
  OVERTAKE_CHECK(in.size() == state_size(), "driver: checkpoint size");
  std::copy(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(delay_.size()), delay_.begin());
  head_ = static_cast<std::size_t>(in[delay_.size()]);
  OVERTAKE_CHECK(head_ < delay_.size(), "driver: checkpoint head index");
  applied_ = in[delay_.size() + 1];
}

}  // namespace overtake::vehicle::detail
