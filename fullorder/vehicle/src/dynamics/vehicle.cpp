// Vehicle: the exchange-step loop around the model (vehicle.hpp).
//
// One exchange step (advance):
//   1. driver      steering-wheel angle for this step (fixed, or preview + delay line)
//   2. inputs      aero load, steering, speed reference held over the step
//   3. integrate   n = ceil(dt / max_step) fixed Runge-Kutta sub-steps, integrator restarted at t
//
// Static equilibrium (constructor): Newton's method on the 11 unknowns (heave, pitch, roll,
// four wheel travels, four wheel spins) that zero the vertical, roll and pitch accelerations of
// the chassis, the four travel accelerations and the four spin accelerations, at the initial
// speed with no load and steady slips; then the relaxed slips are set to the steady ones.
#include "overtake/vehicle/vehicle.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driver/driver.hpp"
#include "dynamics/integrator.hpp"
#include "dynamics/model.hpp"
#include "overtake/base/elementary.hpp"
#include "overtake/base/error.hpp"

namespace overtake::vehicle {

using detail::N;

struct Vehicle::Impl {
  detail::Model model;
  std::array<double, N> y{};
  detail::ExplicitIntegrator integrator;
  detail::Driver driver;
  VehicleOptions options;
  double t = 0.0;
  long exchanges = 0;
  double ratio = 16.0;
  EquilibriumReport equilibrium;

  static void rhs(void* self, double, const double* y, double* yd) {
    static_cast<Impl*>(self)->model.derivatives(y, yd);
  }

  static double steering_ratio(const detail::Model& m) {
    // Overall ratio at the centre: steering-wheel angle per mean front road-wheel angle.
    const double h = 0.01;  // [rad] of steering wheel
    const double d0 = m.table(0).steer(m.rack(h)) - m.table(0).steer(m.rack(-h));
    const double d1 = m.table(1).steer(m.rack(h)) - m.table(1).steer(m.rack(-h));
    const double mean = 0.25 * (d0 + d1) / h;
    OVERTAKE_CHECK(mean > 0.0, "steering: the rack does not steer the front wheels");
    return 1.0 / mean;
  }

  Impl(const VehicleSpec& spec, const VehicleOptions& o)
      : model(spec, o.road_friction),
        integrator(N, y.data(), &Impl::rhs, this, spec.integrator.max_step, spec.integrator.method),
        driver(o.driver, o.driver.lane_centre_y.value_or(o.initial_y), o.initial_x, o.speed, o.exchange_step,
               spec.body.wheelbase, steering_ratio(model), spec.driver.max_steering_wheel_angle,
               spec.driver.steering_rate_limit),
        options(o) {
    ratio = steering_ratio(model);
    model.inputs.speed_reference = o.speed;
    model.inputs.hold_speed = o.driver.hold_speed;
    // The car starts from straight running: the equilibrium is found with the wheels straight,
    // and the driver's steering-wheel angle (a fixed one: a step steer) acts from t = 0 on.
    model.inputs.steering_wheel = 0.0;
    settle();
    model.inputs.steering_wheel = driver.current();
  }

  /// Static equilibrium at the initial speed (see the file comment).
  void settle() {
    const auto& tire = model.tire(0);
    const double R0 = tire.coefficients().UNLOADED_RADIUS;
    std::array<double, N> base{};
    base[detail::iX] = options.initial_x;
    base[detail::iX + 1] = options.initial_y;
    base[detail::iX + 2] = model.design_hub_height();
    base[detail::iU] = options.speed;
    using Vec11 = Eigen::Matrix<double, 11, 1>;
    using Mat11 = Eigen::Matrix<double, 11, 11>;
    Vec11 x = Vec11::Zero();
    const double Fz_guess = model.spec().total_mass() * model.spec().gravity / 4.0;
    for (int i = 0; i < 4; ++i) x(7 + i) = options.speed / tire.effective_rolling_radius(Fz_guess);
    (void)R0;
    auto build = [&](const Vec11& u, std::array<double, N>& s) {
      s = base;
      s[detail::iX + 2] += u(0);
      s[detail::iPhi + 1] = u(1);
      s[detail::iPhi] = u(2);
      // Ground velocity (speed, 0, 0) in the pitched and rolled body axes.
      const double sth = std::sin(u(1)), cth = std::cos(u(1)), sph = std::sin(u(2)), cph = std::cos(u(2));
      s[detail::iU] = options.speed * cth;
      s[detail::iU + 1] = options.speed * sth * sph;
      s[detail::iU + 2] = options.speed * sth * cph;
      for (int i = 0; i < 4; ++i) {
        s[static_cast<std::size_t>(detail::iS + i)] = u(3 + i);
        s[static_cast<std::size_t>(detail::iOm + i)] = u(7 + i);
      }
    };
    auto residual = [&](const Vec11& u) {
      std::array<double, N> s{}, d{};
      build(u, s);
      model.derivatives(s.data(), d.data(), nullptr, true);
      Vec11 r;
      r(0) = d[detail::iU + 2];
      r(1) = d[detail::iP + 1];
      r(2) = d[detail::iP];
      for (int i = 0; i < 4; ++i) {
        r(3 + i) = d[static_cast<std::size_t>(detail::iSd + i)];
        r(7 + i) = d[static_cast<std::size_t>(detail::iOm + i)] * 1e-3;  // rad/s^2, scaled
      }
      return r;
    };
    Vec11 r = residual(x);
    int it = 0;
    for (; it < 60 && r.lpNorm<Eigen::Infinity>() > 1e-10; ++it) {
      Mat11 J;
      for (int j = 0; j < 11; ++j) {
        Vec11 xp = x, xm = x;
        const double h = j >= 7 ? 1e-4 : 1e-7;
        xp(j) += h;
        xm(j) -= h;
        J.col(j) = (residual(xp) - residual(xm)) / (2.0 * h);
      }
      Vec11 dx = J.fullPivLu().solve(-r);
      // Damped Newton: halve the step until the residual decreases.
      double lambda = 1.0;
      Vec11 trial = x + dx;
      Vec11 rt = residual(trial);
      while (rt.lpNorm<Eigen::Infinity>() > r.lpNorm<Eigen::Infinity>() && lambda > 1e-3) {
        lambda *= 0.5;
        trial = x + lambda * dx;
        rt = residual(trial);
      }
      x = trial;
      r = rt;
    }
    if (!(r.lpNorm<Eigen::Infinity>() < 1e-6))
      throw std::runtime_error("vehicle: static equilibrium not found (residual " +
                               std::to_string(r.lpNorm<Eigen::Infinity>()) + " after " + std::to_string(it) +
                               " Newton iterations); check the spring rates against the masses and the tire property "
                               "file's coefficients");
    build(x, y);
    // Relaxed slips start at their steady values.
    detail::Diagnostics diag;
    std::array<double, N> d{};
    model.derivatives(y.data(), d.data(), &diag, true);
    for (int i = 0; i < 4; ++i) {
      y[static_cast<std::size_t>(detail::iAlpha + i)] = diag.wheels[static_cast<std::size_t>(i)].slip_angle;
      y[static_cast<std::size_t>(detail::iKappa + i)] = diag.wheels[static_cast<std::size_t>(i)].slip_ratio;
      equilibrium.wheel_loads[static_cast<std::size_t>(i)] = diag.wheels[static_cast<std::size_t>(i)].Fz;
      equilibrium.travel[static_cast<std::size_t>(i)] = x(3 + i);
    }
    equilibrium.iterations = it;
    equilibrium.residual = r.lpNorm<Eigen::Infinity>();
    equilibrium.heave = x(0);
    equilibrium.pitch = x(1);
    equilibrium.roll = x(2);
    t = 0.0;
  }

  void advance(double dt) {
    OVERTAKE_CHECK(dt > 0.0, "Vehicle::advance: dt must be positive");
    // 1. driver (course angle = yaw + side-slip of the reference point)
    const double u = y[detail::iU], v = y[detail::iU + 1];
    const double course = y[detail::iPhi + 2] + std::atan2(v, std::max(std::abs(u), 0.1));
    model.inputs.steering_wheel = driver.update(t, y[detail::iX], y[detail::iX + 1], course, u, dt);
    // 3. integrate
    const double hmax = model.spec().integrator.max_step;
    const int n = std::max(1, static_cast<int>(std::ceil(dt / hmax - 1e-9)));
    integrator.advance(t, n, dt / n);
    t += dt;
    ++exchanges;
  }
};

VehicleOptions vehicle_options(const base::CarOptions& car, const base::RoadOptions& road, double exchange_step) {
  VehicleOptions o;
  o.speed = car.speed;
  o.initial_x = car.x;
  o.initial_y = car.y;
  o.driver = car.driver;
  o.road_friction = road.friction;
  o.exchange_step = exchange_step;
  return o;
}

Vehicle::Vehicle(const VehicleSpec& spec, const VehicleOptions& options)
    : impl_(std::make_unique<Impl>(spec, options)) {}
Vehicle::~Vehicle() = default;
Vehicle::Vehicle(Vehicle&&) noexcept = default;
Vehicle& Vehicle::operator=(Vehicle&&) noexcept = default;

void Vehicle::set_aero_loads(const base::AeroLoads& loads) { impl_->model.inputs.aero = loads; }
void Vehicle::advance(double dt) { impl_->advance(dt); }
double Vehicle::time() const { return impl_->t; }
const EquilibriumReport& Vehicle::equilibrium() const { return impl_->equilibrium; }
double Vehicle::overall_steering_ratio() const { return impl_->ratio; }
double Vehicle::path_y(double x) const { return impl_->driver.path().y(x); }

std::array<double, Vehicle::kStateSize> Vehicle::state() const { return impl_->y; }

IntegratorStats Vehicle::stats() const {
  IntegratorStats s;
  s.method = impl_->integrator.method();
  s.stages = impl_->integrator.stages();
  s.step = impl_->model.spec().integrator.max_step;
  s.exchanges = impl_->exchanges;
  s.steps = impl_->integrator.total_steps();
  s.rhs_evaluations = impl_->integrator.rhs_evaluations();
  return s;
}

base::CarPose Vehicle::pose() const {
  const auto& y = impl_->y;
  // The position rate of Model::derivatives, R v with R = Rz(psi) Ry(theta) Rx(phi), written out
  // in the same order of operations so that pose().velocity equals outputs().velocity.
  double sf, cf, st, ct, sp, cp;
  numerics::sin_cos(y[detail::iPhi], sf, cf);
  numerics::sin_cos(y[detail::iPhi + 1], st, ct);
  numerics::sin_cos(y[detail::iPhi + 2], sp, cp);
  const double u = y[detail::iU], v = y[detail::iU + 1], w = y[detail::iU + 2];
  base::CarPose p;
  p.position = {y[0], y[1], y[2]};
  p.roll = y[detail::iPhi];
  p.pitch = y[detail::iPhi + 1];
  p.yaw = y[detail::iPhi + 2];
  p.velocity = {cp * ct * u + (cp * st * sf - sp * cf) * v + (cp * st * cf + sp * sf) * w,
                sp * ct * u + (sp * st * sf + cp * cf) * v + (sp * st * cf - cp * sf) * w, -st * u + ct * sf * v + ct * cf * w};
  p.roll_rate = y[detail::iP];
  p.pitch_rate = y[detail::iP + 1];
  p.yaw_rate = y[detail::iP + 2];
  return p;
}

bool Vehicle::state_finite() const {
  for (const double v : impl_->y)
    if (!std::isfinite(v)) return false;
  return true;
}

VehicleOutputs Vehicle::outputs() const {
  const auto& y = impl_->y;
  detail::Diagnostics diag;
  std::array<double, N> d{};
  impl_->model.derivatives(y.data(), d.data(), &diag, false);
  VehicleOutputs o;
  o.time = impl_->t;
  o.position = {y[0], y[1], y[2]};
  o.velocity = {d[0], d[1], d[2]};
  o.velocity_body = {y[detail::iU], y[detail::iU + 1], y[detail::iU + 2]};
  o.roll = y[detail::iPhi];
  o.pitch = y[detail::iPhi + 1];
  o.yaw = y[detail::iPhi + 2];
  o.roll_rate = y[detail::iP];
  o.pitch_rate = y[detail::iP + 1];
  o.yaw_rate = y[detail::iP + 2];
  o.lateral_displacement = y[1] - impl_->options.initial_y;
  o.steering_wheel_angle = impl_->model.inputs.steering_wheel;
  o.drive_torque = diag.drive_torque;
  o.wheels = diag.wheels;
  return o;
}

std::vector<double> Vehicle::checkpoint() const {
  std::vector<double> out;
  out.reserve(1 + N + 6 + 2 + impl_->driver.state_size());
  out.push_back(impl_->t);
  out.insert(out.end(), impl_->y.begin(), impl_->y.end());
  const auto& a = impl_->model.inputs.aero;
  for (int k = 0; k < 3; ++k) out.push_back(a.force(k));
  for (int k = 0; k < 3; ++k) out.push_back(a.moment(k));
  out.push_back(impl_->model.inputs.steering_wheel);
  out.push_back(static_cast<double>(impl_->exchanges));
  const std::size_t at = out.size();
  out.resize(at + impl_->driver.state_size());
  impl_->driver.save(std::span<double>(out).subspan(at));
  return out;
}

void Vehicle::restore(std::span<const double> s) {
  const std::size_t expected = 1 + N + 6 + 2 + impl_->driver.state_size();
  if (s.size() != expected)
    throw std::invalid_argument("Vehicle::restore: checkpoint has " + std::to_string(s.size()) + " values, expected " +
                                std::to_string(expected) + " (different spec or options?)");
  impl_->t = s[0];
  std::copy(s.begin() + 1, s.begin() + 1 + N, impl_->y.begin());
  auto& a = impl_->model.inputs.aero;
  for (int k = 0; k < 3; ++k) a.force(k) = s[static_cast<std::size_t>(1 + N + k)];
  for (int k = 0; k < 3; ++k) a.moment(k) = s[static_cast<std::size_t>(1 + N + 3 + k)];
  impl_->model.inputs.steering_wheel = s[1 + N + 6];
  impl_->exchanges = static_cast<long>(s[1 + N + 7]);
  impl_->driver.load(s.subspan(1 + N + 8));
}

}  // namespace overtake::vehicle
