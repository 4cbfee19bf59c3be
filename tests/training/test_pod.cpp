// POD: a known low-rank field and its energy; truncation rules; the streaming and the randomized
// SVD against the exact in-memory one.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <random>

#include "overtake/training/pod.hpp"

namespace overtake::training {
namespace {

// X(x_i, t_j) = mean(x) + sum_k sigma_k phi_k(x) psi_k(t) with orthonormal phi, psi (known SVD).
struct KnownField {
  Eigen::MatrixXd X;
  Eigen::VectorXd mean;
  Eigen::MatrixXd phi;
  Eigen::VectorXd sigma;
};

KnownField known_field(Eigen::Index m, Eigen::Index n, double noise = 0.0) {
  KnownField f;
  f.sigma = Eigen::Vector4d(40.0, 20.0, 5.0, 1.0);
  f.mean.resize(m);
  Eigen::MatrixXd phi(m, 4), psi(n, 4);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double x = (static_cast<double>(i) + 0.5) / static_cast<double>(m);
    f.mean(i) = 3.0 + x;
    for (int k = 0; k < 4; ++k) phi(i, k) = std::sin((k + 1) * std::numbers::pi * x);
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double t = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
    psi(j, 0) = std::sin(t);
    psi(j, 1) = std::cos(t);
    psi(j, 2) = std::sin(2 * t);
    psi(j, 3) = std::cos(3 * t);
  }
  // Orthonormalise (the columns are already orthogonal; the means of psi are zero).
  f.phi = phi.householderQr().householderQ() * Eigen::MatrixXd::Identity(m, 4);
  const Eigen::MatrixXd q = psi.householderQr().householderQ() * Eigen::MatrixXd::Identity(n, 4);
  f.X = (f.phi * f.sigma.asDiagonal() * q.transpose()).colwise() + f.mean;
  if (noise > 0.0) {
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, noise);
    for (Eigen::Index i = 0; i < f.X.size(); ++i) f.X.data()[i] += g(rng);
  }
  return f;
}

TEST(Pod, RecoversKnownLowRankFieldAndEnergy) {
  const KnownField f = known_field(200, 64);
  const PodBasis b = pod(f.X, EnergyFraction{0.9999});
  ASSERT_EQ(b.rank(), 4);
  EXPECT_LT((b.mean - f.mean).norm(), 1e-10);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(b.singular_values(k), f.sigma(k), 1e-9);
    EXPECT_NEAR(std::abs(b.modes.col(k).dot(f.phi.col(k))), 1.0, 1e-10);  // modes up to sign
  }
  EXPECT_LT(b.singular_values(4), 1e-9);
  const double total = f.sigma.squaredNorm();
  EXPECT_NEAR(b.total_energy, total, 1e-8);
  EXPECT_NEAR(b.captured_energy(), 1.0, 1e-12);
  // Reconstruction from the amplitudes is exact.
  const Eigen::MatrixXd a = b.project(f.X);
  EXPECT_LT(((b.modes * a).colwise() + b.mean - f.X).norm(), 1e-9);
}

TEST(Pod, TruncationRulesAreDistinct) {
  const Eigen::VectorXd s = Eigen::Vector4d(40.0, 20.0, 5.0, 1.0);
  const double total = s.squaredNorm();  // 2026
  EXPECT_EQ(truncation_rank(s, Rank{2}), 2);
  EXPECT_EQ(truncation_rank(s, Rank{10}), 4);
  EXPECT_EQ(truncation_rank(s, EnergyFraction{0.5}), 1);                 // 1600/2026 = 0.79
  EXPECT_EQ(truncation_rank(s, EnergyFraction{2000.0 / total}), 2);      // 2000/2026
  EXPECT_EQ(truncation_rank(s, EnergyFraction{2025.5 / total}), 4);
  EXPECT_EQ(truncation_rank(s, EnergyFraction{1.0}), 4);
  EXPECT_ANY_THROW(truncation_rank(s, Rank{0}));
  EXPECT_ANY_THROW(truncation_rank(s, EnergyFraction{1.5}));
}

TEST(Pod, StreamingAgreesWithInMemory) {
  const KnownField f = known_field(300, 150, 1e-3);
  const PodBasis full = pod(f.X, Rank{4});
  MatrixColumns source(f.X);
  StreamingOptions o;
  o.max_rank = 8;
  o.memory_budget_bytes = 8.0 * 300 * 60;  // forces chunks of a few columns
  StreamingStats stats;
  const PodBasis streamed = streaming_pod(source, Rank{4}, o, &stats);
  EXPECT_GT(stats.chunks, 5);
  EXPECT_LE(stats.peak_bytes, o.memory_budget_bytes);
  ASSERT_EQ(streamed.rank(), 4);
  EXPECT_LT((streamed.mean - full.mean).norm(), 1e-12);
  EXPECT_NEAR(streamed.total_energy, full.total_energy, 1e-9 * full.total_energy);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(streamed.singular_values(k), full.singular_values(k), 1e-6 * full.singular_values(0));
    EXPECT_NEAR(std::abs(streamed.modes.col(k).dot(full.modes.col(k))), 1.0, 1e-6);
  }
  // Energy truncation refers to the whole data in both.
  EXPECT_EQ(streaming_pod(source, EnergyFraction{0.999}, o).rank(), pod(f.X, EnergyFraction{0.999}).rank());
}

// A slowly decaying spectrum like a campaign's fields (s_k = 1/k, 300 modes: the first six hold
// 91 % of the energy): the randomized SVD with the trainer's settings (32 + 10 columns, three
// power iterations) finds the leading modes of the exact one; the energy truncation refers to the
// whole data; the same data gives the same modes.
TEST(Pod, RandomizedAgreesWithExactOnASlowlyDecayingSpectrum) {
  const Eigen::Index m = 900, n = 700, modes = 300;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  auto random_orthonormal = [&](Eigen::Index rows) {
    Eigen::MatrixXd g(rows, modes);
    for (Eigen::Index j = 0; j < modes; ++j)
      for (Eigen::Index i = 0; i < rows; ++i) g(i, j) = normal(rng);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
    return Eigen::MatrixXd(qr.householderQ() * Eigen::MatrixXd::Identity(rows, modes));
  };
  const Eigen::MatrixXd U = random_orthonormal(m), V = random_orthonormal(n);
  Eigen::VectorXd sigma(modes);
  for (Eigen::Index k = 0; k < modes; ++k) sigma(k) = 1.0 / static_cast<double>(k + 1);
  Eigen::MatrixXd X = U * sigma.asDiagonal() * V.transpose();
  X.colwise() += Eigen::VectorXd::LinSpaced(m, 1.0, 2.0);  // a mean to remove

  RandomizedOptions o;  // the trainer's: rank 32, oversampling 10, 3 power iterations
  EXPECT_TRUE(randomized_pays(m, n, o));
  EXPECT_FALSE(randomized_pays(300, 150, o)) << "small data takes the exact SVD";
  const PodBasis exact = pod(X, Rank{6});
  const PodBasis fast = randomized_pod(X, Rank{6}, o);
  ASSERT_EQ(fast.rank(), 6);
  EXPECT_EQ(fast.singular_values.size(), 42);
  EXPECT_NEAR(fast.total_energy, exact.total_energy, 1e-12 * exact.total_energy);
  EXPECT_LT((fast.mean - exact.mean).norm(), 1e-12);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(fast.singular_values(k), exact.singular_values(k), 1e-8 * exact.singular_values(k)) << "mode " << k;
    EXPECT_GT(std::abs(fast.modes.col(k).dot(exact.modes.col(k))), 1.0 - 1e-6) << "mode " << k;
  }
  // 90 % of the energy: six modes in both (s_1..s_6 hold 90.9 %, s_1..s_5 89.2 %).
  EXPECT_EQ(randomized_pod(X, EnergyFraction{0.9}, o).rank(), 6);
  EXPECT_EQ(pod(X, EnergyFraction{0.9}).rank(), 6);
  // Without power iterations the sixth mode is visibly worse: they are what makes it agree.
  RandomizedOptions plain = o;
  plain.power_iterations = 0;
  const PodBasis rough = randomized_pod(X, Rank{6}, plain);
  EXPECT_LT(std::abs(rough.modes.col(5).dot(exact.modes.col(5))), 1.0 - 1e-5);
  // Repeatable: a fixed seed.
  EXPECT_EQ(randomized_pod(X, Rank{6}, o).modes, fast.modes);
}

}  // namespace
}  // namespace overtake::training
