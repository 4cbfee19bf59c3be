#include "overtake/rom/model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "overtake/base/error.hpp"

namespace overtake::rom {

void Envelope::include(std::span<const double> row) {
  OVERTAKE_CHECK(row.size() >= base::kFeatureCount, "a feature row has 11 columns");
  for (std::size_t i = 0; i < base::kFeatureCount; ++i) {
    min[i] = std::min(min[i], row[i]);
    max[i] = std::max(max[i], row[i]);
  }
}

bool Envelope::contains(const base::FeatureRow& row, double tolerance) const {
  for (std::size_t i = 0; i < base::kFeatureCount; ++i) {
    const double slack = tolerance * (max[i] - min[i]);
    if (row[i] < min[i] - slack || row[i] > max[i] + slack) return false;
  }
  return true;
}

QuasiSteadyInputs quasi_steady_inputs(const base::CarFeatures& f) {
  QuasiSteadyInputs in;
  in.x_over_L = f.x_over_L;
  in.lateral_gap = f.lateral_gap;
  in.apparent_yaw = f.apparent_yaw;
  in.relative_yaw = f.partner_yaw - f.own_yaw;
  in.has_partner = f.has_partner ? 1.0 : 0.0;
  return in;
}

QuasiSteadyInputs quasi_steady_inputs(std::span<const double> row) {
  QuasiSteadyInputs in;
  in.x_over_L = row[base::kXOverL];
  in.lateral_gap = row[base::kLateralGap];
  in.apparent_yaw = row[base::kApparentYaw];
  in.relative_yaw = row[base::kPartnerYaw] - row[base::kOwnYaw];
  in.has_partner = row[base::kHasPartner] > 0.5 ? 1.0 : 0.0;
  return in;
}

std::array<double, kControlInputs> control_inputs(const base::CarFeatures& f) {
  const double v = std::max(f.apparent_speed, 1e-6);
  return {f.own_lateral_velocity / v, f.has_partner ? f.partner_lateral_velocity / v : 0.0};
}

int Model::steps_per_exchange(double exchange_step) const {
  if (!(exchange_step > 0.0) || !(time_step > 0.0)) return 0;
  const double k = std::round(exchange_step / time_step);
  if (k < 1.0 || k > 1000.0 || std::fabs(exchange_step - k * time_step) > 1e-9 * std::max(1.0, exchange_step)) return 0;
  return static_cast<int>(k);
}

RomState Model::make_state(std::size_t car, int steps_per_exchange) const {
  OVERTAKE_CHECK(car < cars.size(), "car index within the model");
  OVERTAKE_CHECK(steps_per_exchange >= 1, "Model::make_state: at least one model step per exchange");
  const CarModel& m = cars[car];
  RomState s;
  s.remainder = Eigen::VectorXd::Zero(m.A.rows());
  s.next = Eigen::VectorXd::Zero(m.A.rows());
  s.input = Eigen::VectorXd::Zero(m.B.cols());
  s.field_amplitudes = Eigen::VectorXd::Zero(m.field_amplitude_map.rows());
  s.surface_amplitudes = Eigen::VectorXd::Zero(m.surface_amplitude_map.rows());
  s.dynamic_remainder = m.A.size() > 0 && !(m.A.isZero(0.0) && m.B.isZero(0.0));
  if (s.dynamic_remainder && steps_per_exchange > 1) {
    // K steps of r <- A r + B u with u held: r <- A^K r + (A^(K-1) + ... + A + I) B u.
    s.A_exchange = Eigen::MatrixXd::Identity(m.A.rows(), m.A.cols());
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(m.A.rows(), m.A.cols());
    for (int k = 0; k < steps_per_exchange; ++k) {
      sum += s.A_exchange;
      s.A_exchange = m.A * s.A_exchange;
    }
    s.B_exchange = sum * m.B;
  }
  return s;
}

namespace {
base::AeroCoefficients to_struct(const double* c) { return {c[0], c[1], c[2], c[3], c[4], c[5]}; }
}  // namespace

base::AeroCoefficients Model::quasi_steady_coefficients(std::size_t car, const base::CarFeatures& f) const {
  const CarModel& m = cars[car];
  const QuasiSteadyInputs in = quasi_steady_inputs(f);
  std::array<double, kCoefficients> c{};
  std::array<double, kQuasiSteadyParameters> p{};
  for (std::size_t i = 0; i < kCoefficients; ++i) {
    for (std::size_t j = 0; j < kQuasiSteadyParameters; ++j)
      p[j] = m.coefficient_map(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    c[i] = quasi_steady(p.data(), in);
  }
  return to_struct(c.data());
}

base::AeroCoefficients Model::step(std::size_t car, const base::CarFeatures& f, RomState& state) const {
  const CarModel& m = cars[car];
  const QuasiSteadyInputs in = quasi_steady_inputs(f);
  std::array<double, kQuasiSteadyParameters> p{};
  auto row_eval = [&](const Eigen::MatrixXd& map, Eigen::Index i) {
    for (std::size_t j = 0; j < kQuasiSteadyParameters; ++j) p[j] = map(i, static_cast<Eigen::Index>(j));
    return quasi_steady(p.data(), in);
  };
  std::array<double, kCoefficients> c{};
  for (std::size_t i = 0; i < kCoefficients; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    c[i] = row_eval(m.coefficient_map, ii) + (ii < state.remainder.size() ? state.remainder(ii) : 0.0);
  }
  if (f.has_partner && !m.library.empty()) {
    if (std::isnan(state.start_gap)) {
      state.start_gap = f.lateral_gap;
      state.start_yaw = f.apparent_yaw;
    }
    m.library.add_to(in.x_over_L, state.start_gap, state.start_yaw, in.lateral_gap, c);
  }
  if (state.correction && !m.correction.empty())
    for (std::size_t i = 0; i < kCoefficients; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      c[i] = m.correction.scale(ii) * c[i] + row_eval(m.correction.map, ii);
    }
  if (state.amplitudes) {
    for (Eigen::Index i = 0; i < state.field_amplitudes.size(); ++i) state.field_amplitudes(i) = row_eval(m.field_amplitude_map, i);
    for (Eigen::Index i = 0; i < state.surface_amplitudes.size(); ++i)
      state.surface_amplitudes(i) = row_eval(m.surface_amplitude_map, i);
  }
  // Advance the unsteady remainder: r_{k+1} = A r_k + B u_k.
  if (state.dynamic_remainder && m.A.size() > 0) {
    const auto u = control_inputs(f);
    for (Eigen::Index i = 0; i < state.input.size(); ++i) state.input(i) = u[static_cast<std::size_t>(i)];
    const bool multi = state.A_exchange.size() > 0;
    state.next.noalias() = (multi ? state.A_exchange : m.A) * state.remainder;
    state.next.noalias() += (multi ? state.B_exchange : m.B) * state.input;
    state.remainder.swap(state.next);
  }
  return to_struct(c.data());
}

std::string model_problem(const Model& model) {
  if (!(std::isfinite(model.time_step) && model.time_step > 0.0)) return "its time step is not a finite number > 0";
  if (!(std::isfinite(model.reference_length) && model.reference_length > 0.0)) return "its reference length is not a finite number > 0";
  if (model.cars.empty()) return "it has no car";
  for (const CarModel& m : model.cars) {
    const std::string car = "car '" + m.name + "': ";
    auto finite = [](const auto& a) { return a.size() == 0 || a.allFinite(); };
    const std::pair<const char*, const Eigen::MatrixXd*> arrays[] = {
        {"coefficient_map", &m.coefficient_map}, {"field_amplitude_map", &m.field_amplitude_map},
        {"surface_amplitude_map", &m.surface_amplitude_map}, {"A", &m.A}, {"B", &m.B},
        {"library/values", &m.library.values}, {"library/covered", &m.library.covered}, {"library/drift", &m.library.drift},
        {"library/reach_scores", &m.library.reach_scores}};
    for (const auto& [name, a] : arrays)
      if (!finite(*a)) return car + "'" + name + "' holds non-finite values";
    if (m.coefficient_map.size() == 0) return car + "'coefficient_map' is empty";
    if (model.corrected() != !m.correction.empty())
      return car + (model.corrected() ? "the model is corrected from its base fidelity '" + model.base_fidelity + "' but this car has no correction"
                                      : std::string("it has a fidelity correction but the model names no base fidelity"));
    if (!m.correction.empty()) {
      const auto n = static_cast<Eigen::Index>(kCoefficients), p = static_cast<Eigen::Index>(kQuasiSteadyParameters);
      if (m.correction.scale.size() != n || m.correction.map.rows() != n || m.correction.map.cols() != p)
        return car + "its fidelity correction must hold 6 scales and a 6 x 18 map";
      if (!m.correction.scale.allFinite() || !m.correction.map.allFinite()) return car + "its fidelity correction holds non-finite values";
      for (std::size_t f = 0; f < base::kFeatureCount; ++f)
        if (std::isnan(m.correction.envelope.min[f]) || std::isnan(m.correction.envelope.max[f]))
          return car + "its correction's envelope of feature '" + std::string(base::kFeatureColumns[f]) + "' is not a number";
    }
    if (!finite(m.eigenvalues.real()) || !finite(m.eigenvalues.imag())) return car + "'eigenvalues' hold non-finite values";
    if (!finite(m.field_singular_values) || !finite(m.surface_singular_values)) return car + "the singular values are not finite";
    if (!finite(m.library.gap0) || !finite(m.library.yaw0)) return car + "'library/gap0' or 'yaw0' holds non-finite values";
    if (!(std::isfinite(m.frontal_area) && m.frontal_area > 0.0 && std::isfinite(m.wheelbase) && m.wheelbase > 0.0))
      return car + "its frontal area and wheelbase must be finite numbers > 0";
    for (const double d : {m.length, m.width, m.height})
      if (!(std::isfinite(d) && d >= 0.0 && d < 100.0)) return car + "its body dimensions must be finite numbers in [0, 100) m";
    for (std::size_t f = 0; f < base::kFeatureCount; ++f)
      if (std::isnan(m.envelope.min[f]) || std::isnan(m.envelope.max[f]))
        return car + "its envelope of feature '" + std::string(base::kFeatureColumns[f]) + "' is not a number";
  }
  return {};
}

}  // namespace overtake::rom
