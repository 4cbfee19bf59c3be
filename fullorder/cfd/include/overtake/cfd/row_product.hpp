#pragma once
// The dense product of the pressure solver's transforms, C = A B, with every element's sum in one
// fixed order: c(r, j) = (...((0 + a(r, 0) b(0, j)) + a(r, 1) b(1, j)) + ...) + a(r, n-1) b(n-1, j),
// each product rounded, then added (no fused multiply-add). The result is then the same bit for
// bit whichever vector width the machine offers, so the widest one is taken at run time.
#include <cstddef>
#include <string_view>
#include <vector>

namespace overtake::cfd {

/// The instruction sets the product is compiled for. `automatic` takes the widest the processor
/// supports (and the operating system enables).
enum class RowProductIsa { automatic, baseline, avx2, avx512 };

/// The instruction set `automatic` resolves to on this machine.
RowProductIsa row_product_isa();
std::string_view to_string(RowProductIsa isa);
/// The instruction sets this processor can run (the baseline always: SSE2 on x86-64).
std::vector<RowProductIsa> supported_row_product_isas();

/// C (rows x cols) = A (rows x depth) B (depth x cols). A column-major with leading dimension
/// `lda` (its rows contiguous, lda >= rows); B row-major and dense (b[k cols + j]); C column-major
/// with leading dimension `ldc`. C is overwritten. An instruction set the processor lacks is
/// refused (std::invalid_argument).
void multiply_rows(const double* a, std::ptrdiff_t lda, int rows, int depth, const double* b, int cols, double* c,
                   std::ptrdiff_t ldc, RowProductIsa isa = RowProductIsa::automatic);

}  // namespace overtake::cfd
