#include "overtake/training/pod.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "overtake/base/error.hpp"

namespace overtake::training {

int truncation_rank(const Eigen::VectorXd& s, const Truncation& rule, double total_energy) {
  const auto n = static_cast<int>(s.size());
  if (n == 0) return 0;
  if (const auto* r = std::get_if<Rank>(&rule)) {
    if (r->value < 1) throw base::InputError("", "rank", "expected a rank >= 1, got " + std::to_string(r->value));
    return std::min(r->value, n);
  }
  const double fraction = std::get<EnergyFraction>(rule).value;
  if (!(fraction > 0.0 && fraction <= 1.0))
    throw base::InputError("", "energy", "expected an energy fraction in (0, 1], got " + std::to_string(fraction));
  const double total = total_energy > 0.0 ? total_energy : s.squaredNorm();
  if (total <= 0.0) return 1;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    sum += s(i) * s(i);
    if (sum >= fraction * total * (1.0 - 1e-12)) return i + 1;
  }
  return n;
}

double PodBasis::captured_energy() const {
  if (total_energy <= 0.0) return 1.0;
  return singular_values.head(rank()).squaredNorm() / total_energy;
}

Eigen::MatrixXd PodBasis::project(const Eigen::MatrixXd& snapshots) const {
  return modes.transpose() * (snapshots.colwise() - mean);
}

PodBasis pod(const Eigen::MatrixXd& snapshots, const Truncation& rule) {
  OVERTAKE_CHECK(snapshots.cols() >= 1 && snapshots.rows() >= 1, "POD needs at least one snapshot");
  PodBasis b;
  b.mean = snapshots.rowwise().mean();
  const Eigen::MatrixXd centred = snapshots.colwise() - b.mean;
  Eigen::BDCSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
  b.singular_values = svd.singularValues();
  b.total_energy = centred.squaredNorm();
  const int r = truncation_rank(b.singular_values, rule, b.total_energy);
  b.modes = svd.matrixU().leftCols(r);
  return b;
}

namespace {
/// Orthonormal basis of the columns of Y (thin Householder Q).
Eigen::MatrixXd orthonormal_columns(const Eigen::MatrixXd& Y) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Y);
  return qr.householderQ() * Eigen::MatrixXd::Identity(Y.rows(), Y.cols());
}
}  // namespace

bool randomized_pays(Eigen::Index m, Eigen::Index n, const RandomizedOptions& options) {
  return 4 * static_cast<Eigen::Index>(options.rank + options.oversampling) <= std::min(m, n);
}

PodBasis randomized_pod(Eigen::MatrixXd A, const Truncation& rule, const RandomizedOptions& options) {
  OVERTAKE_CHECK(A.cols() >= 1 && A.rows() >= 1, "POD needs at least one snapshot");
  if (options.rank < 1 || options.oversampling < 0 || options.power_iterations < 0)
    throw base::InputError("", "randomized SVD", "expected rank >= 1, oversampling >= 0 and power iterations >= 0");
  PodBasis b;
  b.mean = A.rowwise().mean();
  A.colwise() -= b.mean;
  b.total_energy = A.squaredNorm();
  const Eigen::Index l = std::min<Eigen::Index>(options.rank + options.oversampling, std::min(A.rows(), A.cols()));
  // Gaussian test matrix from a fixed seed (libstdc++'s normal_distribution is deterministic).
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd omega(A.cols(), l);
  for (Eigen::Index j = 0; j < l; ++j)
    for (Eigen::Index i = 0; i < A.cols(); ++i) omega(i, j) = normal(rng);
  Eigen::MatrixXd Q = orthonormal_columns(A * omega);
  for (int it = 0; it < options.power_iterations; ++it) {
    const Eigen::MatrixXd Z = orthonormal_columns(A.transpose() * Q);
    Q = orthonormal_columns(A * Z);
  }
  const Eigen::MatrixXd B = Q.transpose() * A;  // l x n
  Eigen::BDCSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeThinU);
  b.singular_values = svd.singularValues();
  const int r = std::min<int>(truncation_rank(b.singular_values, rule, b.total_energy), options.rank);
  b.modes = Q * svd.matrixU().leftCols(r);
  return b;
}

PodBasis streaming_pod(ColumnSource& source, const Truncation& rule, const StreamingOptions& options, StreamingStats* stats) {
  const Eigen::Index m = source.rows(), n = source.columns();
  OVERTAKE_CHECK(m >= 1 && n >= 1, "streaming POD needs at least one snapshot");
  const Eigen::Index k_max = std::min<Eigen::Index>(options.max_rank, std::min(m, n));
  // Live arrays of one update, in doubles: U (m k), chunk C, P, Q and the QR's factor (4 m c),
  // the new U (m k), K and its SVD (~4 (k + c)^2). Solve for the largest c within the budget.
  const double budget = options.memory_budget_bytes / 8.0;
  auto doubles_for = [&](double c) {
    const double k = static_cast<double>(k_max);
    return 2.0 * static_cast<double>(m) * k + 4.0 * static_cast<double>(m) * c + 4.0 * (k + c) * (k + c) + 2.0 * static_cast<double>(m);
  };
  Eigen::Index c = std::min<Eigen::Index>(options.max_chunk_columns, n);
  while (c > 1 && doubles_for(static_cast<double>(c)) > budget) c = c * 3 / 4;
  if (doubles_for(static_cast<double>(c)) > budget)
    throw base::InputError("", "memory-budget",
                           "the streaming SVD of " + std::to_string(m) + "-row snapshots at rank " + std::to_string(k_max) +
                               " needs " + std::to_string(doubles_for(1.0) * 8.0 / 1048576.0) + " MiB, more than the budget");

  PodBasis b;
  // Pass 1: the mean.
  b.mean = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd column(m);
  for (Eigen::Index j = 0; j < n; ++j) {
    source.read(j, column);
    b.mean += column;
  }
  b.mean /= static_cast<double>(n);

  // Pass 2: Brand's update chunk by chunk.
  Eigen::MatrixXd U(m, 0);
  Eigen::VectorXd s(0);
  Eigen::MatrixXd C(m, c);
  double peak = 0.0;
  Eigen::Index chunks = 0;
  for (Eigen::Index first = 0; first < n; first += c) {
    const Eigen::Index cols = std::min(c, n - first);
    for (Eigen::Index j = 0; j < cols; ++j) {
      source.read(first + j, column);
      C.col(j) = column - b.mean;
    }
    auto chunk = C.leftCols(cols);
    b.total_energy += chunk.squaredNorm();
    const Eigen::Index k = U.cols();
    // 1. Projection onto the current basis, twice (classical Gram-Schmidt re-orthogonalised).
    Eigen::MatrixXd M = U.transpose() * chunk;
    Eigen::MatrixXd P = chunk - U * M;
    const Eigen::MatrixXd M2 = U.transpose() * P;
    P.noalias() -= U * M2;
    M += M2;
    // 2. New directions.
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(P);
    const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(m, cols);
    const Eigen::MatrixXd R = Q.transpose() * P;
    // 3. The small core matrix.
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(k + cols, k + cols);
    K.topLeftCorner(k, k) = s.asDiagonal();
    K.topRightCorner(k, cols) = M;
    K.bottomRightCorner(cols, cols) = R;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(K, Eigen::ComputeFullU);
    // 4. Rotate and truncate.
    const Eigen::Index k_new = std::min<Eigen::Index>(k_max, k + cols);
    Eigen::MatrixXd U_new(m, k_new);
    U_new.noalias() = U * svd.matrixU().topLeftCorner(k, k_new);
    U_new.noalias() += Q * svd.matrixU().bottomLeftCorner(cols, k_new);
    const double live = static_cast<double>(U.size() + C.size() + P.size() + Q.size() + qr.matrixQR().size() + U_new.size() +
                                            K.size() * 2 + M.size() * 2 + 2 * m);
    peak = std::max(peak, live * 8.0);
    U = std::move(U_new);
    s = svd.singularValues().head(k_new);
    ++chunks;
  }
  b.singular_values = s;
  const int r = truncation_rank(s, rule, b.total_energy);
  b.modes = U.leftCols(r);
  if (stats) *stats = {c, chunks, peak};
  return b;
}

}  // namespace overtake::training
