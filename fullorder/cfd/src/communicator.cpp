// One process as a communicator, and the slabs of an axis (overtake/cfd/communicator.hpp).
#include "overtake/cfd/communicator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace overtake::cfd {

void SingleProcess::send(int to, int, const double*, std::size_t) {
  throw std::logic_error("one process has no rank " + std::to_string(to) + " to send to");
}

void SingleProcess::receive(int from, int, double*, std::size_t) {
  throw std::logic_error("one process has no rank " + std::to_string(from) + " to receive from");
}

Slab split_cells(int n, int ranks, int rank, int minimum) {
  if (ranks < 1 || rank < 0 || rank >= ranks) throw std::invalid_argument("rank " + std::to_string(rank) + " of " + std::to_string(ranks));
  if (n / ranks < minimum)
    throw std::invalid_argument(std::to_string(n) + " cells along x cannot be shared by " + std::to_string(ranks) + " ranks: each needs at least " +
                                std::to_string(minimum) + " (at most " + std::to_string(n / minimum) + " ranks)");
  const int base = n / ranks, extra = n % ranks;
  const int begin = rank * base + std::min(rank, extra);
  return {begin, begin + base + (rank < extra ? 1 : 0)};
}

int owner_of(int i, int n, int ranks) {
  const int base = n / ranks, extra = n % ranks;
  const int wide = extra * (base + 1);  // the first `extra` ranks hold base + 1 cells
  return i < wide ? i / (base + 1) : extra + (i - wide) / base;
}

}  // namespace overtake::cfd
