// Proper orthogonal decomposition of snapshot matrices (columns = snapshots), mean removed.
//
// In memory, exact: thin SVD of the centred matrix by Eigen's BDCSVD (divide and conquer), every
// singular value. Its cost, about 4 m^2 n for m rows and n >= m snapshots, is minutes for a
// campaign's fields (5292 rows x 10 000 snapshots).
// In memory, randomized (N. Halko, P. G. Martinsson, J. A. Tropp, "Finding structure with
// randomness", SIAM Review 53(2), 2011, algorithms 4.4 and 5.1): the leading l = k + p singular
// triplets from a Gaussian sketch Y = A Omega (n x l), q power iterations re-orthonormalised at
// every half step (Q = orth(A orth(A^T Q))), B = Q^T A (l x n) and the SVD of B. Cost about
// (4q + 4) m n l; the error of the j-th mode shrinks like (s_{l+1} / s_j)^(2q+1). The total energy
// ||A||_F^2 is exact, so an energy-fraction truncation refers to the whole data; the singular
// values beyond l are not computed.
// Streaming: Brand's incremental SVD (M. Brand, "Fast low-rank modifications of the thin singular
// value decomposition", Linear Algebra Appl. 415, 2006), fed chunk by chunk from a ColumnSource
// (e.g. a snapshot dataset on disk) so that memory stays within a budget:
//   pass 1: the mean (one column at a time);
//   pass 2: for each chunk C (centred, m x c):
//     1. M = U^T C, P = C - U M (re-orthogonalised once),      projection onto the current basis
//     2. P = Q R (thin Householder QR),                          the new directions
//     3. K = [diag(s) M; 0 R], K = U_K S_K V_K^T (small SVD),    (k + c) x (k + c)
//     4. U <- [U Q] U_K, s <- diag(S_K), truncated to max_rank.  right vectors are not kept
// The total energy sum ||C||_F^2 is accumulated exactly, so an energy-fraction truncation of the
// streamed basis refers to the whole data, as the in-memory one does.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <variant>

namespace overtake::training {

/// Keep exactly this many modes (fewer if the data has fewer).
struct Rank {
  int value = 1;
};
/// Keep the fewest modes whose energy (sum of squared singular values) reaches this fraction, in (0, 1].
struct EnergyFraction {
  double value = 0.99;
};
/// The truncation rule: a rank or an energy fraction, never an overloaded number.
using Truncation = std::variant<Rank, EnergyFraction>;

/// Modes to keep for singular values `s` (descending) under `rule`; `total_energy` is the sum of
/// all squared singular values of the data (defaults to s.squaredNorm()). At least 1.
int truncation_rank(const Eigen::VectorXd& s, const Truncation& rule, double total_energy = -1.0);

struct PodBasis {
  Eigen::VectorXd mean;             ///< [m]
  Eigen::MatrixXd modes;            ///< [m, rank], orthonormal columns
  Eigen::VectorXd singular_values;  ///< every one computed (descending); the first `rank` are kept
  double total_energy = 0.0;        ///< sum of squared singular values of the centred data
  int rank() const { return static_cast<int>(modes.cols()); }
  /// Fraction of total_energy held by the kept modes.
  double captured_energy() const;
  /// Amplitudes a = modes^T (x - mean) of the columns of `snapshots`: [rank, n].
  Eigen::MatrixXd project(const Eigen::MatrixXd& snapshots) const;
};

/// POD of the columns of `snapshots` (in memory).
PodBasis pod(const Eigen::MatrixXd& snapshots, const Truncation& rule);

struct RandomizedOptions {
  int rank = 32;              ///< k: modes wanted (upper bound on the result)
  int oversampling = 10;      ///< p: extra sketch columns
  int power_iterations = 3;   ///< q
  unsigned long long seed = 20110101;  ///< of the Gaussian sketch: the same data gives the same modes
};

/// Randomized POD of the columns of `snapshots` (in memory; centred in place, hence by value):
/// at most min(k + p, m, n) singular values, the exact total energy.
PodBasis randomized_pod(Eigen::MatrixXd snapshots, const Truncation& rule, const RandomizedOptions& options);

/// True when the randomized POD's sketch is at most a quarter of the smaller dimension of an
/// m x n snapshot matrix; below that the exact SVD is cheap and used instead (method `auto`).
bool randomized_pays(Eigen::Index m, Eigen::Index n, const RandomizedOptions& options);

/// Columns read one at a time from somewhere (a file, a generator).
class ColumnSource {
 public:
  virtual ~ColumnSource() = default;
  virtual Eigen::Index rows() const = 0;
  virtual Eigen::Index columns() const = 0;
  /// Writes column j into `out` (size rows()).
  virtual void read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> out) = 0;
};

/// A matrix seen as a ColumnSource (tests).
class MatrixColumns final : public ColumnSource {
 public:
  explicit MatrixColumns(const Eigen::MatrixXd& m) : m_(m) {}
  Eigen::Index rows() const override { return m_.rows(); }
  Eigen::Index columns() const override { return m_.cols(); }
  void read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> out) override { out = m_.col(j); }

 private:
  const Eigen::MatrixXd& m_;
};

struct StreamingOptions {
  double memory_budget_bytes = 1024.0 * 1024.0 * 1024.0;  ///< for the SVD's own arrays [bytes]
  int max_rank = 32;            ///< modes carried between chunks (upper bound on the result)
  Eigen::Index max_chunk_columns = 256;
};

struct StreamingStats {
  Eigen::Index chunk_columns = 0;
  Eigen::Index chunks = 0;
  double peak_bytes = 0.0;  ///< largest sum of the SVD's live arrays [bytes]
};

/// Streaming POD: throws InputError when even one column plus the basis exceeds the budget.
PodBasis streaming_pod(ColumnSource& source, const Truncation& rule, const StreamingOptions& options,
                       StreamingStats* stats = nullptr);

}  // namespace overtake::training
