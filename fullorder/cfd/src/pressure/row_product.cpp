// The transforms' dense product (overtake/cfd/row_product.hpp) in register tiles: a tile of
// P vectors of W rows by J columns keeps its P x J sums in registers while k runs from 0 to
// depth - 1, so every element is summed in the order of the header whatever W, P and J are; the
// instruction set only changes how many elements advance at once. This file is compiled with
// -ffp-contract=off (CMakeLists.txt): a fused multiply-add would round differently.
#include "overtake/cfd/row_product.hpp"

#include <stdexcept>
#include <string>

namespace overtake::cfd {

namespace {

// W doubles, loaded and stored unaligned; W = 1 is a plain double. The vectors never cross a call
// that is not inlined, so the ABI notes of -Wpsabi about passing them do not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
typedef double Double2 __attribute__((vector_size(16), aligned(8), may_alias));
typedef double Double4 __attribute__((vector_size(32), aligned(8), may_alias));
typedef double Double8 __attribute__((vector_size(64), aligned(8), may_alias));
template <int W> struct VectorOf;
template <> struct VectorOf<1> { using type = double; };
template <> struct VectorOf<2> { using type = Double2; };
template <> struct VectorOf<4> { using type = Double4; };
template <> struct VectorOf<8> { using type = Double8; };

template <int W>
struct Lane {
  using type = typename VectorOf<W>::type;
  [[gnu::always_inline]] static type load(const double* p) {
    if constexpr (W == 1) return *p;
    else return *reinterpret_cast<const type*>(p);
  }
  [[gnu::always_inline]] static void store(double* p, type v) {
    if constexpr (W == 1) *p = v;
    else *reinterpret_cast<type*>(p) = v;
  }
  [[gnu::always_inline]] static type splat(double s) {
    if constexpr (W == 1) {
      return s;
    } else {
      type v;
      for (int i = 0; i < W; ++i) v[i] = s;
      return v;
    }
  }
  [[gnu::always_inline]] static type zero() { return splat(0.0); }
};

struct Operands {
  const double* a;
  std::ptrdiff_t lda;
  int rows, depth;
  const double* b;
  int cols;
  double* c;
  std::ptrdiff_t ldc;
};

// The P W x J tile at row r and column j.
template <int W, int P, int J>
[[gnu::always_inline]] inline void tile(const Operands& o, int r, int j) {
  using L = Lane<W>;
  typename L::type sum[P][J];
  for (int p = 0; p < P; ++p)
    for (int q = 0; q < J; ++q) sum[p][q] = L::zero();
  const double* a = o.a + r;
  const double* b = o.b + j;
  for (int k = 0; k < o.depth; ++k, a += o.lda, b += o.cols) {
    typename L::type x[P];
    for (int p = 0; p < P; ++p) x[p] = L::load(a + p * W);
    for (int q = 0; q < J; ++q) {
      const typename L::type y = L::splat(b[q]);
      for (int p = 0; p < P; ++p) sum[p][q] = sum[p][q] + x[p] * y;
    }
  }
  for (int q = 0; q < J; ++q)
    for (int p = 0; p < P; ++p) L::store(o.c + r + p * W + static_cast<std::ptrdiff_t>(j + q) * o.ldc, sum[p][q]);
}

// Rows from `r` in tiles of P W rows (all columns), as long as whole tiles fit; returns the first
// row left over.
template <int W, int P, int J>
[[gnu::always_inline]] inline int row_tiles(const Operands& o, int r) {
  for (; r + P * W <= o.rows; r += P * W) {
    int j = 0;
    for (; j + J <= o.cols; j += J) tile<W, P, J>(o, r, j);
    for (; j < o.cols; ++j) tile<W, P, 1>(o, r, j);
  }
  return r;
}

// Widest tiles first, then narrower ones for the rows left over.
template <int W, int P, int J>
[[gnu::always_inline]] inline void product(const Operands& o) {
  int r = row_tiles<W, P, J>(o, 0);
  if constexpr (W >= 8) r = row_tiles<8, 1, J>(o, r);
  if constexpr (W >= 4) r = row_tiles<4, 1, J>(o, r);
  r = row_tiles<2, 1, J>(o, r);
  row_tiles<1, 1, J>(o, r);
}

// The baseline: SSE2 on x86-64, the compiler's own vectors elsewhere.
void product_baseline(const Operands& o) { product<2, 2, 4>(o); }
#if defined(__x86_64__)
__attribute__((target("avx2"))) void product_avx2(const Operands& o) { product<4, 2, 4>(o); }
__attribute__((target("avx512f"))) void product_avx512(const Operands& o) { product<8, 2, 8>(o); }
#else
void product_avx2(const Operands& o) { product_baseline(o); }
void product_avx512(const Operands& o) { product_baseline(o); }
#endif

bool supported(RowProductIsa isa) {
  switch (isa) {
    case RowProductIsa::automatic:
    case RowProductIsa::baseline: return true;
#if defined(__x86_64__)
    case RowProductIsa::avx2: return __builtin_cpu_supports("avx2");
    case RowProductIsa::avx512: return __builtin_cpu_supports("avx512f");
#else
    case RowProductIsa::avx2:
    case RowProductIsa::avx512: return false;
#endif
  }
  return false;
}

}  // namespace

RowProductIsa row_product_isa() {
  static const RowProductIsa widest = supported(RowProductIsa::avx512) ? RowProductIsa::avx512
                                      : supported(RowProductIsa::avx2) ? RowProductIsa::avx2
                                                                        : RowProductIsa::baseline;
  return widest;
}

std::string_view to_string(RowProductIsa isa) {
  switch (isa) {
    case RowProductIsa::automatic: return "automatic";
    case RowProductIsa::baseline: return "baseline";
    case RowProductIsa::avx2: return "avx2";
    case RowProductIsa::avx512: return "avx512";
  }
  return "?";
}

std::vector<RowProductIsa> supported_row_product_isas() {
  std::vector<RowProductIsa> out;
  for (RowProductIsa isa : {RowProductIsa::baseline, RowProductIsa::avx2, RowProductIsa::avx512})
    if (supported(isa)) out.push_back(isa);
  return out;
}

void multiply_rows(const double* a, std::ptrdiff_t lda, int rows, int depth, const double* b, int cols, double* c,
                   std::ptrdiff_t ldc, RowProductIsa isa) {
  if (rows < 0 || depth < 0 || cols < 0 || lda < rows || ldc < rows)
    throw std::invalid_argument("multiply_rows: negative size or leading dimension below the row count");
  if (!supported(isa))
    throw std::invalid_argument("multiply_rows: this processor does not support " + std::string(to_string(isa)));
  if (isa == RowProductIsa::automatic) isa = row_product_isa();
  const Operands o{a, lda, rows, depth, b, cols, c, ldc};
  switch (isa) {
    case RowProductIsa::avx512: product_avx512(o); break;
    case RowProductIsa::avx2: product_avx2(o); break;
    default: product_baseline(o); break;
  }
}

}  // namespace overtake::cfd
