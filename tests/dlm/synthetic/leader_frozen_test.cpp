// The test and blind leaders are frozen: the evaluation sets of every earlier model were spoken
// by them, so a training-side change (the composer) must not move one byte of what they say.
// The checksums below were taken from speak() before the composer existed.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/hash.h"
#include "core/random.h"
#include "dlm/synthetic/leader.h"
#include "geometry/pose.h"

using namespace s2t::dlm::synthetic;

namespace {
using s2t::geometry::kPi;

// A few hundred directives of every kind, magnitude and length 1-3, drawn from a fixed seed.
std::vector<Directive> manyDirectives() {
  s2t::core::SplitMix64 r(20261216);
  const Magnitude vague[] = {Magnitude::Unstated, Magnitude::Small, Magnitude::Couple, Magnitude::Few};
  auto one = [&]() -> Step {
    const double d = 0.1 + 0.05 * double(r.below(238));  // 0.1 .. 11.95 m, exact in metres
    switch (r.below(12)) {
      case 0:
        return Step::forward(d);
      case 1:
        return Step::backward(d);
      case 2:
        return Step::left(d);
      case 3:
        return Step::right(d);
      case 4:
        return Step::diagonal(d, (r.chance(0.5) ? 1 : 3) * kPi / 4 * (r.chance(0.5) ? 1 : -1));
      case 5:
        return Step::turn((5 + 5 * double(r.below(36))) * kPi / 180 * (r.chance(0.5) ? 1 : -1));
      case 6:
        return Step::turn(r.chance(0.5) ? 1 : -1, r.chance(0.5) ? Magnitude::Slight : Magnitude::Unstated);
      case 7:
        return Step::turnAround();
      case 8:
        return Step::vague(Action(1 + r.below(4)), vague[r.below(4)]);
      case 9:
        return Step::goal(d, r.pick(std::vector<double>{0, kPi / 2, -kPi / 2, kPi}));
      case 10:
        return Step::undirected(d);
      default:
        return Step::stop();
    }
  };
  std::vector<Directive> out;
  for (int i = 0; i < 300; ++i) {
    std::vector<Step> steps;
    const std::size_t n = 1 + r.below(3);
    for (std::size_t k = 0; k < n; ++k) steps.push_back(one());
    out.emplace_back(steps);
  }
  return out;
}

std::uint64_t checksumOf(const std::vector<LeaderStyle>& styles) {
  std::uint64_t h = s2t::core::kFnvOffsetBasis;
  const auto ds = manyDirectives();
  for (const auto& st : styles)
    for (std::size_t i = 0; i < ds.size(); ++i) {
      const std::string t = speak(ds[i], st, std::uint64_t(i) * 7919 + 3) + "\n";
      h = s2t::core::fnv1a(t.data(), t.size(), h);
    }
  return h;
}
}  // namespace

TEST(LeaderFrozen, TestAndBlindLeadersSayExactlyWhatTheyAlwaysSaid) {
  const std::uint64_t test = checksumOf(testLeaders()), blind = checksumOf(blindLeaders());
  EXPECT_EQ(test, 0x837db4e858b8b85bull);
  EXPECT_EQ(blind, 0x27aae5361b293767ull);
}
