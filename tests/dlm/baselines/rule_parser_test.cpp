// The rule parser: commands of COMMANDS.md's table give the table's pose, driven turn-then-go;
// a command no rule reads is refused; the baseline file round-trips.

#include "dlm/training/rule_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace s2t::dlm::training {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

struct Case {
  const char* command;
  double x, y, theta_deg;
};

// The command in the test's listing, not the bytes of the struct.
void PrintTo(const Case& c, std::ostream* out) {
  *out << '"' << c.command << '"';
}

class RuleParserPose : public testing::TestWithParam<Case> {};

TEST_P(RuleParserPose, GivesTheCommandsMdPose) {
  const Case c = GetParam();
  const RuleParserBaseline rule;
  model::SampleOptions o;
  o.samples = 3;
  const model::MotionSamples m = rule.sample(c.command, o);
  ASSERT_TRUE(m.ok()) << c.command << ": " << m.message << " (" << m.standardized << ")";
  ASSERT_EQ(m.samples.size(), 3u);
  const geometry::Pose2 end = m.consensus.back();
  // The rule driver has no subjective error: the convention's pose to rounding.
  EXPECT_NEAR(end.x, c.x, 1e-6) << c.command << " (" << m.standardized << ")";
  EXPECT_NEAR(end.y, c.y, 1e-6) << c.command;
  EXPECT_NEAR(geometry::wrapAngle(end.theta - c.theta_deg * kDeg), 0.0, 1e-6) << c.command;
  for (const geometry::Path2& s : m.samples) EXPECT_EQ(s.size(), m.consensus.size());
}

INSTANTIATE_TEST_SUITE_P(
    CommandsMd, RuleParserPose,
    testing::Values(Case{"move forward 5 meters", 5, 0, 0}, Case{"go back three meters", -3, 0, 0},
                    Case{"move 4 meters to the left", 0, 4, 90}, Case{"go right five meters", 0, -5, -90},
                    Case{"turn left", 0, 0, 90}, Case{"turn right 30 degrees", 0, 0, -30},
                    Case{"rotate clockwise 90", 0, 0, -90}, Case{"turn around", 0, 0, 180},
                    Case{"turn slightly right", 0, 0, -15}, Case{"move forward a little", 0.5, 0, 0},
                    Case{"move a bit to the left", 0, 0, 15}, Case{"move forward a couple of meters", 2, 0, 0},
                    Case{"move forward", 1, 0, 0}, Case{"move 2 meters", 2, 0, 0}, Case{"stop", 0, 0, 0},
                    Case{"I am standing on your left, three meters away", 0, 3, 90},
                    Case{"I'm behind you 3 meters", -3, 0, 180}, Case{"turn left and go forward two meters", 0, 2, 90},
                    Case{"go diagonally forward left 2 m", 2 * std::sqrt(0.5), 2 * std::sqrt(0.5), 45}));

TEST(RuleParser, RefusesWhatNoRuleReads) {
  const RuleParserBaseline rule;
  EXPECT_FALSE(rule.sample("banana purple", {}).ok());
  EXPECT_FALSE(rule.sample("", {}).ok());
}

TEST(RuleParser, DrivesTurnThenGo) {
  // "left 3 m": the whole turn is made before the robot leaves the origin.
  const RuleParserBaseline rule;
  const model::MotionSamples m = rule.sample("move 3 meters to the left", {});
  ASSERT_TRUE(m.ok());
  for (const geometry::Pose2& p : m.consensus)
    if (std::hypot(p.x, p.y) > 0.05) EXPECT_NEAR(p.theta, 90 * kDeg, 1e-6);
}

TEST(RuleParser, TheFileRoundTrips) {
  const std::string path = testing::TempDir() + "rule.baseline";
  RuleParserBaseline(22, 1.0).save(path);
  const auto loaded = loadBaseline(path);
  EXPECT_EQ(loaded->kind(), BaselineKind::kRuleParser);
  EXPECT_EQ(loaded->parameterCount(), 0);
  EXPECT_NEAR(loaded->sample("move forward 2 m", {}).consensus.back().x, 2.0, 1e-6);
}

TEST(BaselineFile, AMissingOrCorruptFileIsABaselineErrorNamingItWithoutABacktrace) {
  const std::string corrupt = testing::TempDir() + "corrupt.baseline";
  std::ofstream(corrupt) << "not a baseline";
  for (const std::string& path : {testing::TempDir() + "absent.baseline", corrupt}) {
    try {
      loadBaseline(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const BaselineError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_EQ(what.find("frame #"), std::string::npos) << what;  // LibTorch's C++ backtrace
    }
  }
}

}  // namespace
}  // namespace s2t::dlm::training
