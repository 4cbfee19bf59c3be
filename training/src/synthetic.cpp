#include "overtake/training/synthetic.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "overtake/base/conventions.hpp"
#include "overtake/base/error.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/rom/model.hpp"

namespace overtake::training {

namespace {

using rom::kQuasiSteadyParameters;

// One row of a coefficient map: isolated (c0, c_beta, c_beta2) and two bumps (a, mu, sigma, lambda).
Eigen::RowVectorXd row(double c0, double cb, double cb2, double a1, double mu1, double s1, double a2, double mu2, double s2,
                       double lambda) {
  Eigen::RowVectorXd p = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(kQuasiSteadyParameters));
  p << c0, cb, cb2, 0.0, a1, 0.0, lambda, mu1, 0.0, s1, 0.0, a2, 0.0, lambda, mu2, 0.0, s2, 0.0;
  return p;
}

}  // namespace

SyntheticTruth synthetic_truth() {
  SyntheticTruth t;
  // Car 1 (overtaken): drag peaks near X/L = 0, side force lowest near X/L = -0.6 (the reference
  // study's findings), yaw moment following the side force.
  Eigen::MatrixXd car1(6, static_cast<Eigen::Index>(kQuasiSteadyParameters));
  car1.row(0) = row(0.30, 0.0, 0.8, -0.04, -1.5, 0.5, 0.10, 0.0, 0.4, 2.0);   // C_D
  car1.row(1) = row(0.00, 2.0, 0.0, -0.30, -0.6, 0.5, 0.12, 0.8, 0.6, 1.5);   // C_S
  car1.row(2) = row(0.10, 0.0, 0.3, 0.03, -0.8, 0.6, -0.02, 0.6, 0.5, 2.0);   // C_L
  car1.row(3) = row(0.00, 0.5, 0.0, -0.06, -0.6, 0.5, 0.03, 0.8, 0.6, 1.5);   // C_Mx
  car1.row(4) = row(0.02, 0.0, 0.1, 0.01, -1.0, 0.6, -0.01, 0.5, 0.5, 2.0);   // C_My
  car1.row(5) = row(0.00, 0.6, 0.0, -0.09, -0.6, 0.5, 0.05, 0.5, 0.5, 1.5);   // C_Mz
  // Car 2 (overtaking) sees the mirror image in its own X/L = -(study's X/L), in the partner's wake.
  Eigen::MatrixXd car2 = car1;
  for (Eigen::Index i = 0; i < 6; ++i) {
    std::swap(car2(i, 4), car2(i, 11));
    std::swap(car2(i, 9), car2(i, 16));
    const double mu1 = car1(i, 14), mu2 = car1(i, 7);
    car2(i, 7) = -mu1;
    car2(i, 14) = -mu2;
    car2(i, 4) *= 1.3;
    car2(i, 11) *= 1.3;
  }
  t.coefficient_map = {car1, car2};
  t.A = Eigen::MatrixXd::Zero(6, 6);
  t.A.diagonal() << 0.90, 0.0, 0.80, 0.80, 0.80, 0.0;
  // C_S and C_Mz share a lightly damped oscillation (a wake mode): modulus 0.97, 0.1 rad per step.
  const double rho = 0.97, theta = 0.1;
  t.A(1, 1) = rho * std::cos(theta);
  t.A(1, 5) = -rho * std::sin(theta);
  t.A(5, 1) = rho * std::sin(theta);
  t.A(5, 5) = rho * std::cos(theta);
  t.B = Eigen::MatrixXd::Zero(6, 2);
  t.B.col(0) << 0.004, 0.06, 0.0, 0.01, 0.0, 0.02;
  t.B.col(1) << 0.002, 0.02, 0.0, 0.0, 0.0, 0.01;
  return t;
}

SyntheticTruth make_synthetic_dataset(const SyntheticDatasetOptions& o, const std::filesystem::path& path) {
  const SyntheticTruth truth = synthetic_truth();
  const double density = 1.204;
  base::BodyDimensions body;
  const double L = body.length;
  const double relative_speed = o.speed_2 - o.speed_1;
  const double duration = (o.x_over_L_end - o.x_over_L_start) * L / relative_speed;
  const auto n_steps = static_cast<std::int64_t>(std::floor(duration / o.time_step + 1e-9));
  const double omega = 2.0 * std::numbers::pi * o.lateral_motion_frequency;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);

  io::SnapshotRunInfo run;
  run.scenario = o.scenario;
  run.coupling = o.coupling;
  run.grid = "synthetic";
  run.fidelity = o.fidelity;
  const bool discrepancy = !o.discrepancy_scale.empty();
  OVERTAKE_CHECK(!discrepancy || (o.discrepancy_scale.size() == 6 && o.discrepancy_map.rows() == 6 &&
                                  o.discrepancy_map.cols() == static_cast<Eigen::Index>(rom::kQuasiSteadyParameters)),
                 "a synthetic discrepancy of 6 scales and a 6 x 18 map");
  run.grid_description = std::to_string(o.nx) + " x " + std::to_string(o.ny) + " box cells (closed forms, no grid)";
  run.time_step = o.time_step;
  run.snapshot_every_steps = o.snapshot_every_steps;
  run.reference_length = L;
  run.density = density;
  run.configuration = "synthetic:\n  crosswind_speed: " + std::to_string(o.crosswind_speed) +
                      "\n  lateral_spacing: " + std::to_string(o.lateral_spacing) + "\n  seed: " + std::to_string(o.seed) + "\n" +
                      (o.replica > 0 ? "replica: " + std::to_string(o.replica) + "\n" : std::string());

  // Sampling box: body frame, 1 m around the footprint; stations around the rectangular outline.
  const double x_front = body.front_to_reference, x_rear = body.front_to_reference - L, half_w = body.width / 2.0;
  io::SnapshotBox box;
  box.origin = {x_rear - 1.0, -half_w - 1.0};
  box.spacing = {(L + 2.0) / o.nx, (body.width + 2.0) / o.ny};
  box.shape = {o.nx, o.ny};
  Eigen::MatrixXd stations(o.n_stations, 2);
  const double perimeter = 2.0 * (L + body.width);
  for (int i = 0; i < o.n_stations; ++i) {
    // From the foremost point (front, centre line) counter-clockwise: front-left half edge, left
    // side rearward, rear, right side forward, front-right half edge.
    double s = perimeter * i / o.n_stations;
    double x = 0, y = 0;
    if (s < half_w) { x = x_front; y = s; }
    else if ((s -= half_w) < L) { x = x_front - s; y = half_w; }
    else if ((s -= L) < body.width) { x = x_rear; y = half_w - s; }
    else if ((s -= body.width) < L) { x = x_rear + s; y = -half_w; }
    else { s -= L; x = x_front; y = -half_w + s; }
    stations.row(i) << x, y;
  }
  std::vector<io::SnapshotCarInfo> infos(2);
  for (int c = 0; c < 2; ++c) {
    infos[static_cast<std::size_t>(c)].name = c == 0 ? "car1" : "car2";
    infos[static_cast<std::size_t>(c)].body = body;
    infos[static_cast<std::size_t>(c)].box = box;
    infos[static_cast<std::size_t>(c)].stations = stations;
  }
  io::SnapshotWriter writer(path, run, infos);

  // Spatial modes of the field, stacked [u; v; p] over the box (row-major [ny, nx]).
  const std::size_t cells = box.cells();
  auto cell_xy = [&](std::size_t k) {
    const double x = box.origin[0] + (static_cast<double>(k % static_cast<std::size_t>(o.nx)) + 0.5) * box.spacing[0];
    const double y = box.origin[1] + (static_cast<double>(k / static_cast<std::size_t>(o.nx)) + 0.5) * box.spacing[1];
    return std::pair{x, y};
  };
  std::vector<std::uint8_t> mask(cells);
  for (std::size_t k = 0; k < cells; ++k) {
    const auto [x, y] = cell_xy(k);
    mask[k] = (x > x_rear && x < x_front && std::abs(y) < half_w) ? 0 : 1;
  }

  std::vector<base::CarPlanarState> cars(2);
  std::array<Eigen::VectorXd, 2> remainder = {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)};
  std::vector<io::CarStepRow> rows(2);
  std::vector<io::CarSnapshot> snaps(2);
  const Eigen::Vector2d wind(0.0, o.crosswind_speed);
  const double y2_0 = body.width + o.lateral_spacing;
  for (std::int64_t step = 1; step <= n_steps; ++step) {
    const double t = static_cast<double>(step) * o.time_step;
    for (int c = 0; c < 2; ++c) {
      const double phase = c == 0 ? 0.0 : 1.3;
      const double amp = o.lateral_velocity_amplitude;
      base::CarPlanarState& s = cars[static_cast<std::size_t>(c)];
      s.body = body;
      s.vx = c == 0 ? o.speed_1 : o.speed_2;
      s.x = c == 0 ? o.speed_1 * t : o.x_over_L_start * L + o.speed_2 * t;
      s.vy = amp * std::sin(omega * t + phase);
      s.y = (c == 0 ? 0.0 : y2_0) + amp / omega * (std::cos(phase) - std::cos(omega * t + phase));
      s.yaw = std::atan2(s.vy, s.vx);
      s.yaw_rate = amp * omega * std::cos(omega * t + phase) / s.vx;
    }
    for (std::size_t c = 0; c < 2; ++c) {
      const base::CarFeatures f = base::car_features(cars, c, wind, density, L);
      io::CarStepRow& r = rows[c];
      r.features = base::to_feature_row(f);
      const rom::QuasiSteadyInputs in = rom::quasi_steady_inputs(f);
      for (Eigen::Index i = 0; i < 6; ++i) {
        const Eigen::RowVectorXd p = truth.coefficient_map[c].row(i);
        double value = rom::quasi_steady(p.data(), in) + remainder[c](i);
        if (discrepancy) {
          const Eigen::RowVectorXd d = o.discrepancy_map.row(i);
          value = o.discrepancy_scale[static_cast<std::size_t>(i)] * value + rom::quasi_steady(d.data(), in);
        }
        r.coefficients[static_cast<std::size_t>(i)] = value + o.coefficient_noise * normal(rng);
      }
      const base::AeroCoefficients ac{r.coefficients[0], r.coefficients[1], r.coefficients[2],
                                      r.coefficients[3], r.coefficients[4], r.coefficients[5]};
      const base::AeroLoads loads = base::from_coefficients(ac, f.dynamic_pressure, body.frontal_area, body.wheelbase);
      r.loads = {loads.force.x(), loads.force.y(), loads.force.z(), loads.moment.x(), loads.moment.y(), loads.moment.z()};
      const base::CarPlanarState& s = cars[c];
      r.state = {s.x, s.y, s.yaw, s.vx, s.vy, s.yaw_rate, 0.0, 0.0, 0.0, 0.0, 0.0};
      r.wind = {wind.x(), wind.y()};

      if (step % o.snapshot_every_steps == 0) {
        // Amplitudes of the four field modes and the surface-pressure terms.
        const double bumpiness = f.has_partner ? std::exp(-0.5 * std::pow((f.x_over_L + 0.3) / 0.7, 2)) *
                                                     std::exp(-std::max(f.lateral_gap, 0.0) / 1.5)
                                               : 0.0;
        const double a0 = f.apparent_speed, a1 = f.apparent_speed * std::sin(f.apparent_yaw), a2 = 10.0 * bumpiness,
                     a3 = 40.0 * remainder[c](1);
        io::CarSnapshot& sn = snaps[c];
        sn.mask = mask;
        sn.u.assign(cells, 0.0f);
        sn.v.assign(cells, 0.0f);
        sn.p.assign(cells, 0.0f);
        const double side = c == 0 ? 1.0 : -1.0;  // the partner's side
        for (std::size_t k = 0; k < cells; ++k) {
          if (!mask[k]) continue;
          const auto [x, y] = cell_xy(k);
          const double X = x / (L / 2.0 + 1.0), Y = y / (half_w + 1.0);
          const double u = a0 * (1.0 - 0.3 * std::exp(-4.0 * Y * Y)) + a2 * std::sin(std::numbers::pi * X) * (side * Y > 0 ? 1.0 : 0.2) +
                           a3 * std::cos(std::numbers::pi * X) * Y;
          const double v = a1 * (1.0 + 0.2 * X) + a2 * 0.5 * std::cos(std::numbers::pi * Y) + a3 * std::sin(2.0 * std::numbers::pi * X);
          const double p = 0.5 * density * (a0 * a0 * 0.1 * std::cos(std::numbers::pi * X) + a1 * a0 * 0.2 * Y +
                                            a2 * a0 * 0.05 * std::exp(-2.0 * (side * Y - 0.8) * (side * Y - 0.8)));
          sn.u[k] = static_cast<float>(u + o.field_noise * normal(rng));
          sn.v[k] = static_cast<float>(v + o.field_noise * normal(rng));
          sn.p[k] = static_cast<float>(p + o.field_noise * f.dynamic_pressure * normal(rng));
        }
        sn.surface_pressure.resize(static_cast<std::size_t>(o.n_stations));
        for (int i = 0; i < o.n_stations; ++i) {
          const double arc = static_cast<double>(i) / o.n_stations;
          const double cp = std::cos(2.0 * std::numbers::pi * arc) + f.apparent_yaw * std::sin(2.0 * std::numbers::pi * arc) +
                            bumpiness * std::sin(4.0 * std::numbers::pi * arc);
          sn.surface_pressure[static_cast<std::size_t>(i)] = static_cast<float>(f.dynamic_pressure * cp);
        }
      }
      // Advance the unsteady remainder with the car's own motion inputs.
      const auto u = rom::control_inputs(f);
      remainder[c] = truth.A * remainder[c] + truth.B * Eigen::Vector2d(u[0], u[1]);
    }
    writer.append_step(t, rows);
    if (step % o.snapshot_every_steps == 0) writer.append_snapshot(step, t, snaps);
  }
  writer.commit("complete");
  return truth;
}

}  // namespace overtake::training
