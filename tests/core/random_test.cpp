// The project's portable random numbers: the reference sequence of
// splitmix64, so datasets and corruptions are the same bytes everywhere.

#include "core/random.h"

#include <gtest/gtest.h>

namespace s2t::core {
namespace {

TEST(SplitMix64, MatchesTheReferenceSequence) {
  // Reference values of splitmix64 seeded with 0 (Vigna's splitmix64.c).
  SplitMix64 rng(0);
  EXPECT_EQ(rng.next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(rng.next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(rng.next(), 0x06C45D188009454FULL);
  SplitMix64 u(42);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    ASSERT_LT(u.below(7), 7u);
  }
}

}  // namespace
}  // namespace s2t::core
