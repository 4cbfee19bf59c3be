// The pressure transforms' dense product: one order of sums on every instruction set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "overtake/cfd/row_product.hpp"

using namespace overtake::cfd;

namespace {
// c(r, j) = sum over k in order, each product rounded before the sum: the header's definition.
std::vector<double> in_order(const std::vector<double>& a, int lda, int rows, int depth, const std::vector<double>& b, int cols, int ldc) {
  std::vector<double> c(static_cast<std::size_t>(ldc) * static_cast<std::size_t>(cols), -7.0);
  for (int j = 0; j < cols; ++j)
    for (int r = 0; r < rows; ++r) {
      double sum = 0.0;
      for (int k = 0; k < depth; ++k) {
        const double product = a[static_cast<std::size_t>(r + k * lda)] * b[static_cast<std::size_t>(k * cols + j)];
        sum = sum + product;
      }
      c[static_cast<std::size_t>(r + j * ldc)] = sum;
    }
  return c;
}
}  // namespace

TEST(RowProduct, EveryInstructionSetSumsInTheSameOrderToTheBit) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const std::vector<RowProductIsa> isas = supported_row_product_isas();
  ASSERT_FALSE(isas.empty());
  // Shapes around every tile edge: rows across the 16/8/4/2/1 tiles, columns across 8/4/1.
  for (int rows : {1, 2, 3, 5, 8, 15, 16, 17, 31, 46, 64})
    for (int depth : {1, 7, 33})
      for (int cols : {1, 3, 4, 9, 17}) {
        const int lda = rows + 3, ldc = rows + 2;
        std::vector<double> a(static_cast<std::size_t>(lda) * static_cast<std::size_t>(depth));
        std::vector<double> b(static_cast<std::size_t>(depth) * static_cast<std::size_t>(cols));
        // Values of many magnitudes, so that a different order or a fused multiply-add shows.
        for (double& x : a) x = uniform(rng) * std::ldexp(1.0, static_cast<int>(uniform(rng) * 30));
        for (double& x : b) x = uniform(rng);
        const std::vector<double> expected = in_order(a, lda, rows, depth, b, cols, ldc);
        for (RowProductIsa isa : isas) {
          std::vector<double> c(expected.size(), -7.0);
          multiply_rows(a.data(), lda, rows, depth, b.data(), cols, c.data(), ldc, isa);
          for (int j = 0; j < cols; ++j)
            for (int r = 0; r < ldc; ++r) {
              const auto i = static_cast<std::size_t>(r + j * ldc);
              // Bitwise: the rows past `rows` are left as they were.
              ASSERT_EQ(std::memcmp(&c[i], &expected[i], sizeof(double)), 0)
                  << to_string(isa) << " rows " << rows << " depth " << depth << " cols " << cols << " at (" << r << ", " << j
                  << "): " << c[i] << " against " << expected[i];
            }
        }
      }
}

TEST(RowProduct, TheAutomaticChoiceIsOneThisProcessorRuns) {
  const std::vector<RowProductIsa> isas = supported_row_product_isas();
  EXPECT_EQ(isas.front(), RowProductIsa::baseline);
  EXPECT_EQ(row_product_isa(), isas.back());
}

TEST(RowProduct, ALeadingDimensionBelowTheRowsIsRefused) {
  std::vector<double> a(16, 1.0), b(16, 1.0), c(16, 0.0);
  EXPECT_THROW(multiply_rows(a.data(), 2, 4, 2, b.data(), 2, c.data(), 4), std::invalid_argument);
  EXPECT_THROW(multiply_rows(a.data(), 4, 4, 2, b.data(), 2, c.data(), 3), std::invalid_argument);
  EXPECT_THROW(multiply_rows(a.data(), 4, -1, 2, b.data(), 2, c.data(), 4), std::invalid_argument);
}
