// The slabs of an axis among ranks (cfd::split_cells) and the one-process communicator.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "overtake/cfd/communicator.hpp"

using namespace overtake;

TEST(SplitCells, TheSlabsCoverTheAxisInRankOrderWithinOneCellOfEachOtherAndOwnerOfFindsThem) {
  for (int n : {7, 64, 942})
    for (int ranks : {1, 2, 3, 5}) {
      int next = 0, smallest = n, largest = 0;
      for (int r = 0; r < ranks; ++r) {
        const cfd::Slab s = cfd::split_cells(n, ranks, r);
        EXPECT_EQ(s.begin, next);
        for (int i = s.begin; i < s.end; ++i) EXPECT_EQ(cfd::owner_of(i, n, ranks), r) << "cell " << i << " of " << n;
        next = s.end;
        smallest = std::min(smallest, s.cells());
        largest = std::max(largest, s.cells());
      }
      EXPECT_EQ(next, n);
      EXPECT_LE(largest - smallest, 1);
    }
}

TEST(SplitCells, TooManyRanksForTheCellsAreRefusedWithTheLargestCountThatFits) {
  try {
    cfd::split_cells(10, 4, 0, 3);
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 3 ranks"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cfd::split_cells(10, 2, 2), std::invalid_argument);
}

TEST(SingleProcess, HasNoPartnerToSendTo) {
  cfd::SingleProcess one;
  EXPECT_EQ(one.size(), 1);
  double x = 1.0;
  EXPECT_THROW(one.send(1, 0, &x, 1), std::logic_error);
  EXPECT_THROW(one.receive(1, 0, &x, 1), std::logic_error);
  std::vector<double> v{1.0, 2.0};
  EXPECT_EQ(one.gather(v), v);
}
