// The ADI sweeps' lines along x across ranks, each rank a slab of their rows (momentum/
// implicit_diffusion.cpp, turbulence/rng_k_epsilon.cpp). Internal header.
#pragma once

#include <omp.h>

#include <algorithm>
#include <vector>

#include "flow_state.hpp"
#include "line_solver.hpp"

namespace overtake::cfd {

inline constexpr int kLineForwardTag = 201, kLineBackwardTag = 202;

// One ADI sweep of lines along x whose rows are shared among the ranks in order, this rank's
// rows [first, first + n) of every line (its slab's): in each of `planes` planes `lines` lines,
// taken kLineBatch at a time as sweep_lines does. The forward elimination runs rank after rank
// (each batch starts from the previous rank's last eliminated row), the back substitution from
// the last rank back, both in chunks of batches so that neighbours work on different chunks at
// once; each batch's eliminated rows wait in State::line_store between the passes. The ghost rule
// lo applies on the lines' first row (the first rank), hi on their last (the last rank). Each line
// goes through thomas()'s operations in thomas()'s order: the one-rank result to the bit.
template <class Wanted, class Row, class Store>
OVERTAKE_CFD_LINE_CLONES void sweep_x_lines_across(FlowSolver::State& s, int planes, int lines, int n, int first, double lo, double hi, Wanted wanted,
                                                   Row row, Store store) {
  constexpr int W = kLineBatch;
  Communicator& comm = *s.comm;
  const bool first_rank = s.rank == 0, last_rank = s.rank == s.ranks - 1;
  const int blocks = (lines + W - 1) / W, batches = planes * blocks;
  if (batches == 0 || n <= 0) return;
  const int chunks = std::min(batches, 32);
  const auto chunk_begin = [&](int c) { return static_cast<int>(static_cast<long>(batches) * c / chunks); };
  const std::size_t per_batch = 2 * static_cast<std::size_t>(n) * W;  // the eliminated c and d
  if (s.line_store.size() < per_batch * static_cast<std::size_t>(batches)) s.line_store.resize(per_batch * static_cast<std::size_t>(batches));
  const int most = batches / chunks + 1;
  std::vector<double> in(2 * W * static_cast<std::size_t>(most)), out(2 * W * static_cast<std::size_t>(most));
  const int m = s.line_length;
  for (int c = 0; c < chunks; ++c) {
    const int b0 = chunk_begin(c), b1 = chunk_begin(c + 1);
    const auto values = 2 * W * static_cast<std::size_t>(b1 - b0);
    if (!first_rank) comm.receive(s.rank - 1, kLineForwardTag, in.data(), values);
#pragma omp parallel for schedule(static)
    for (int bt = b0; bt < b1; ++bt) {
      const int k = bt / blocks, p0 = (bt % blocks) * W;
      LineBatch L(s.batch_scratch, omp_get_thread_num(), m);
      bool lane[W];
      for (int l = 0; l < W; ++l) lane[l] = p0 + l < lines && wanted(k, p0 + l);
      assemble_line_batch(L, n, lane, [&](int q, int l, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        row(k, p0 + l, first + q, lower, diagonal, upper, right);
      });
      for (int l = 0; l < W; ++l) {
        if (!lane[l]) continue;
        if (first_rank) L.b[l] += lo * L.a[l];
        if (last_rank) L.b[(n - 1) * W + l] += hi * L.c[(n - 1) * W + l];
      }
      const double* from = first_rank ? nullptr : in.data() + 2 * W * static_cast<std::size_t>(bt - b0);
      thomas_batch_forward(n, L.a, L.b, L.c, L.d, from, from == nullptr ? nullptr : from + W);
      double* kept = s.line_store.data() + per_batch * static_cast<std::size_t>(bt);
      std::copy(L.c, L.c + n * W, kept);
      std::copy(L.d, L.d + n * W, kept + n * W);
      if (!last_rank) {
        double* to = out.data() + 2 * W * static_cast<std::size_t>(bt - b0);
        std::copy(L.c + (n - 1) * W, L.c + n * W, to);
        std::copy(L.d + (n - 1) * W, L.d + n * W, to + W);
      }
    }
    if (!last_rank) comm.send(s.rank + 1, kLineForwardTag, out.data(), values);
  }
  for (int c = 0; c < chunks; ++c) {
    const int b0 = chunk_begin(c), b1 = chunk_begin(c + 1);
    const auto values = W * static_cast<std::size_t>(b1 - b0);
    if (!last_rank) comm.receive(s.rank + 1, kLineBackwardTag, in.data(), values);
#pragma omp parallel for schedule(static)
    for (int bt = b0; bt < b1; ++bt) {
      const int k = bt / blocks, p0 = (bt % blocks) * W;
      double* kept = s.line_store.data() + per_batch * static_cast<std::size_t>(bt);
      double* d = kept + n * W;
      thomas_batch_backward(n, kept, d, last_rank ? nullptr : in.data() + W * static_cast<std::size_t>(bt - b0));
      for (int l = 0; l < W; ++l) {
        if (!(p0 + l < lines && wanted(k, p0 + l))) continue;
        for (int q = 0; q < n; ++q) store(k, p0 + l, first + q, d[q * W + l]);
      }
      if (!first_rank) std::copy(d, d + W, out.data() + W * static_cast<std::size_t>(bt - b0));
    }
    if (!first_rank) comm.send(s.rank - 1, kLineBackwardTag, out.data(), values);
  }
}

}  // namespace overtake::cfd
