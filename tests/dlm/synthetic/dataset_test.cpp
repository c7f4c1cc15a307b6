// Datasets: the same seed gives the same bytes, the counts of the full
// configs meet the minimums, a damaged file is refused clearly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "dlm/synthetic/dataset_file.h"
#include "dlm/synthetic/leader.h"

using namespace s2t::dlm::synthetic;

namespace {
DatasetConfig small(std::uint64_t seed, Split split = Split::Train) {
  DatasetConfig c = split == Split::Train ? DatasetConfig::training(seed) : DatasetConfig::testSet(seed);
  c.sessions = 6;
  c.pairs_per_session = 10;
  c.paraphrases = split == Split::Train ? 5 : 0;
  return c;
}

std::string errorOf(const std::vector<std::uint8_t>& bytes) {
  try {
    deserialize(bytes);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Dataset, FullConfigsMeetThePapersCounts) {
  const DatasetPlan train = plan(DatasetConfig::training(1));
  EXPECT_GE(train.sessions, 680);
  EXPECT_EQ(train.leader_styles, 14);
  EXPECT_EQ(train.driver_styles, 19);
  EXPECT_GE(train.base_pairs, 18500);
  EXPECT_GE(train.total_pairs, 500000);
  const DatasetPlan test = plan(DatasetConfig::testSet(1));
  EXPECT_GE(test.total_pairs, 6590);
  EXPECT_EQ(test.leader_styles, 10);
  EXPECT_EQ(test.driver_styles, 10);
}

TEST(Dataset, GenerationMatchesItsPlan) {
  for (Split s : {Split::Train, Split::Test}) {
    const DatasetConfig c = small(3, s);
    const Dataset ds = generate(c);
    const DatasetPlan p = plan(c);
    EXPECT_EQ(int(ds.sessions.size()), p.sessions);
    EXPECT_EQ(int(ds.trajectories.size()), p.base_pairs);
    EXPECT_EQ(int(ds.utterances.size()), p.total_pairs);
    for (const auto& t : ds.trajectories) {
      ASSERT_EQ(t.poses.size(), 22u);
      EXPECT_LT(t.moving_poses, 22);  // every motion ends inside the horizon
      for (const auto& q : t.poses) ASSERT_TRUE(s2t::geometry::isFinite(q));
    }
  }
}

TEST(Dataset, SameSeedSameBytesOtherSeedOtherBytes) {
  const auto a = serialize(generate(small(7)));
  const auto b = serialize(generate(small(7)));
  const auto c = serialize(generate(small(8)));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  const Dataset back = deserialize(a);
  EXPECT_EQ(serialize(back), a);  // the reader loses nothing the writer wrote
}

TEST(Dataset, SplitsUseDisjointStylesAndTrainingNeverSaysHeldOutWords) {
  const Dataset train = generate(small(5));
  const Dataset test = generate(small(5, Split::Test));
  for (const auto& n : train.leaders) EXPECT_EQ(n.rfind("train-", 0), 0u);
  for (const auto& n : test.drivers) EXPECT_EQ(n.rfind("test-", 0), 0u);
  std::set<std::string> held(heldOutWords().begin(), heldOutWords().end());
  held.insert(blindWords().begin(), blindWords().end());
  for (const auto& u : train.utterances) {
    std::string w;
    for (char ch : u.text + " ") {
      const char c = char(std::tolower(static_cast<unsigned char>(ch)));
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '\'')
        w += c;
      else {
        ASSERT_FALSE(held.count(w)) << u.text;
        w.clear();
      }
    }
  }
  int paraphrases = 0;
  for (const auto& u : train.utterances) paraphrases += u.paraphrase;
  EXPECT_EQ(paraphrases, 6 * 10 * 5);
}

TEST(Dataset, BlindSetIsTheTestSetInOtherWords) {
  DatasetConfig c = DatasetConfig::blindSet(5);
  c.sessions = 6;
  c.pairs_per_session = 10;
  const Dataset blind = generate(c);
  const Dataset test = generate(small(5, Split::Test));
  EXPECT_EQ(blind.split, Split::Blind);
  ASSERT_EQ(blind.trajectories.size(), test.trajectories.size());
  int same_words = 0;
  for (std::size_t i = 0; i < test.trajectories.size(); ++i) {
    EXPECT_EQ(describe(blind.trajectories[i].directive), describe(test.trajectories[i].directive));
    same_words += blind.utterances[i].text == test.utterances[i].text;
  }
  EXPECT_LT(same_words, int(test.trajectories.size())) << "the blind leaders speak like the test leaders";
  for (const auto& n : blind.leaders) EXPECT_EQ(n.rfind("blind-", 0), 0u) << n;
}

TEST(Dataset, RefusesWrongMagicVersionTruncationAndCorruption) {
  const auto good = serialize(generate(small(9)));
  auto bad = good;
  bad[0] = 'X';
  EXPECT_NE(errorOf(bad).find("magic"), std::string::npos) << errorOf(bad);
  bad = good;
  bad[8] = 99;
  EXPECT_NE(errorOf(bad).find("version 99"), std::string::npos) << errorOf(bad);
  bad.assign(good.begin(), good.begin() + long(good.size() / 2));
  EXPECT_NE(errorOf(bad).find("truncated"), std::string::npos) << errorOf(bad);
  bad.assign(good.begin(), good.begin() + 10);
  EXPECT_NE(errorOf(bad).find("truncated"), std::string::npos) << errorOf(bad);
  bad = good;
  bad[good.size() / 2] ^= 0x5A;
  EXPECT_NE(errorOf(bad), "");
  EXPECT_EQ(errorOf(good), "");
  EXPECT_THROW(readDataset("/nonexistent/x.s2td"), DatasetError);
  const std::string path = ::testing::TempDir() + "dlm_dataset_test.s2td";
  writeDataset(deserialize(good), path);
  EXPECT_EQ(readDataset(path).utterances.size(), 6u * 10u * 6u);
  std::remove(path.c_str());
}

// COMMANDS.md's diagonal is "D along +-45 deg (or the angle said)": the leaders also say the
// angle, and the demonstration ends along it.
TEST(Dataset, DiagonalsAtASaidAngleAreAskedAndDriven) {
  DatasetConfig c = small(5);
  c.sessions = 60;
  c.paraphrases = 0;
  const Dataset ds = generate(c);
  int angled = 0;
  for (const auto& u : ds.utterances) {
    const Trajectory& t = ds.trajectories[u.trajectory];
    if (t.directive.steps.size() != 1 || t.directive.steps[0].action != Action::Diagonal) continue;
    const double deg = std::abs(t.directive.steps[0].angle) * 180 / M_PI;
    if (std::abs(deg - 45) < 1e-6 || std::abs(deg - 135) < 1e-6) continue;
    ++angled;
    EXPECT_NE(u.text.find("deg"), std::string::npos) << u.text;  // "degrees" or "deg"
    const auto end = t.poses.back();
    const double bearing = std::atan2(end.y, end.x) * 180 / M_PI;
    EXPECT_NEAR(std::abs(bearing), deg, 12.0) << u.text;  // the drivers' few per cent of spread
  }
  EXPECT_GE(angled, 10);
}

// What a model learns of 11 m it learns from the training set: with long coverage, moves of 9 m
// and more are asked in every direction (backward and the rear diagonals too, which people seldom
// ask for so far), up to a guard band past 12 m; people's training set and the test set keep
// 0.1-12 m.
TEST(Dataset, LongCoverageAsksForLongMovesInEveryDirectionAndTheTestSetKeepsPeoplesRange) {
  const auto longMovesByOctant = [](const Dataset& ds, double& longest) {
    std::vector<int> octants(8, 0);
    for (const auto& t : ds.trajectories) {
      for (const Step& st : t.directive.steps)
        if (isTranslation(st.action)) longest = std::max(longest, st.distance);
      if (t.directive.steps.size() != 1 || !isTranslation(t.directive.steps[0].action)) continue;
      const auto end = t.poses.back();
      if (std::hypot(end.x, end.y) < 9.0) continue;
      const int octant = int(std::lround(std::atan2(end.y, end.x) / (M_PI / 4)) + 8) % 8;
      ++octants[std::size_t(octant)];
    }
    return octants;
  };
  DatasetConfig people = DatasetConfig::training(1);
  people.sessions = 240;
  people.paraphrases = 0;
  double longest_long = 0, longest_people = 0, longest_test = 0;
  const std::vector<int> octants = longMovesByOctant(generate(DatasetConfig::withLongCoverage(people)), longest_long);
  const std::vector<int> fewer = longMovesByOctant(generate(people), longest_people);
  for (int o = 0; o < 8; ++o) EXPECT_GE(octants[std::size_t(o)], 36) << "octant at " << 45 * o << " deg";
  EXPECT_LT(*std::min_element(fewer.begin(), fewer.end()), 36);  // the gap it fills
  EXPECT_GT(longest_long, 12.0);
  EXPECT_LE(longest_long, 12.5 + 1e-9);
  EXPECT_LE(longest_people, 12.0 + 1e-9);
  longMovesByOctant(generate(DatasetConfig::testSet(1)), longest_test);
  EXPECT_LE(longest_test, 12.0 + 1e-9);
}
