// What the flow solver asks of the processes it is spread over, without naming MPI: the full
// order's grid is cut into slabs along x (each process, a rank, owns a range of cells), and the
// parts of a step that cross a cut (the ghost layers, the tridiagonal lines along x, the loads and
// the step's checks) exchange values through this interface. The MPI module implements it on an
// MPI communicator (overtake/mpi/communicator.hpp); one process alone is `SingleProcess`.
//
// Every call is made by every rank in the same order (point-to-point calls by the pair). Values
// are doubles; tags tell apart the messages of one pair that may be in flight together.
#pragma once

#include <cstddef>
#include <vector>

namespace overtake::cfd {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Sends n values to rank `to`. Returns once `data` may be reused; the message is delivered
  /// whether or not the receiver has asked for it yet (no two ranks wait on each other's sends).
  virtual void send(int to, int tag, const double* data, std::size_t n) = 0;
  /// Receives exactly n values from rank `from` with `tag` (waits for them).
  virtual void receive(int from, int tag, double* data, std::size_t n) = 0;
  /// Every rank's `values` replaced by the element-wise maximum (or sum) over the ranks. The sum
  /// adds the ranks' values in rank order, so every rank holds the same bits.
  virtual void max(double* values, std::size_t n) = 0;
  virtual void sum(double* values, std::size_t n) = 0;
  /// Every rank's `mine` (any length) concatenated in rank order, on every rank.
  virtual std::vector<double> gather(const std::vector<double>& mine) = 0;
  /// Rank `root`'s n values to every rank.
  virtual void broadcast(double* values, std::size_t n, int root) = 0;
};

/// One process: rank 0 of 1. Sends and receives have no partner and are refused.
class SingleProcess final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void send(int to, int tag, const double* data, std::size_t n) override;
  void receive(int from, int tag, double* data, std::size_t n) override;
  void max(double*, std::size_t) override {}
  void sum(double*, std::size_t) override {}
  std::vector<double> gather(const std::vector<double>& mine) override { return mine; }
  void broadcast(double*, std::size_t, int) override {}
};

/// A range [begin, end) of the n cells along an axis.
struct Slab {
  int begin = 0, end = 0;
  int cells() const { return end - begin; }
  bool operator==(const Slab&) const = default;
};

/// Rank r's share of n cells among `ranks`: contiguous, in rank order, sizes differing by at most
/// one (the first n % ranks ranks take one more). Throws std::invalid_argument when a rank would
/// own fewer than `minimum` cells, naming n and the rank count.
Slab split_cells(int n, int ranks, int rank, int minimum = 1);

/// The rank whose split_cells slab of n cells among `ranks` holds cell i (0 <= i < n).
int owner_of(int i, int n, int ranks);

}  // namespace overtake::cfd
