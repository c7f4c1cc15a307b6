#include "dlm/model/command_parts.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dlm/model/directive_model.h"
#include "dlm/synthetic/dataset.h"
#include "dlm/tiny_training.h"
#include "dlm/training/trainer.h"

namespace s2t::dlm::model {
namespace {

const text::Standardizer& standardizer() {
  static const text::Standardizer s;
  return s;
}

TEST(CommandParts, EachPartKeepsOnlyItsOwnWordsAndNumbers) {
  const text::StandardizedCommand c =
      standardizer().standardize("turn left 30 degrees, then go forward 8 meters and then back up two meters");
  ASSERT_TRUE(c.ok()) << c.message;
  const std::vector<text::StandardizedCommand> parts = splitParts(c);
  ASSERT_EQ(parts.size(), 3u) << c.text;
  ASSERT_EQ(parts[0].slots.size(), 1u);
  EXPECT_EQ(parts[0].slots[0].kind, text::QuantityKind::kAngle);
  ASSERT_EQ(parts[1].slots.size(), 1u);
  EXPECT_DOUBLE_EQ(parts[1].slots[0].value, 8.0);
  ASSERT_EQ(parts[2].slots.size(), 1u);
  EXPECT_DOUBLE_EQ(parts[2].slots[0].value, 2.0);
  for (const auto& p : parts) {
    EXPECT_TRUE(p.ok());
    EXPECT_EQ(p.segments.size(), 1u);
    EXPECT_EQ(p.text.find(" then "), std::string::npos) << p.text;
  }
}

TEST(CommandParts, ScaleIsTheSpokenDistanceAboveTheFloor) {
  auto scaleOf = [](const char* words) { return partScale(splitParts(standardizer().standardize(words))[0], 2.0); };
  EXPECT_DOUBLE_EQ(scaleOf("move forward 11 meters"), 11.0);
  EXPECT_NEAR(scaleOf("go back 20 feet"), 20 * 0.3048, 1e-9);
  EXPECT_DOUBLE_EQ(scaleOf("move forward half a meter"), 2.0);  // below the floor
  EXPECT_DOUBLE_EQ(scaleOf("turn right 45 degrees"), 2.0);      // an angle is not a length
  EXPECT_DOUBLE_EQ(scaleOf("move a few meters to the left"), 2.0);
}

TEST(CommandParts, ABareNumberIsMetresWhereThePartDoesNotTurn) {
  auto scaleOf = [](const char* words, bool bare) {
    return partScale(splitParts(standardizer().standardize(words))[0], 2.0, bare);
  };
  EXPECT_DOUBLE_EQ(scaleOf("forward 7", true), 7.0);
  EXPECT_DOUBLE_EQ(scaleOf("I'm 9 behind you", true), 9.0);
  // The standardizer now says the metres itself (a distance with no unit), for every model file.
  EXPECT_DOUBLE_EQ(scaleOf("forward 7", false), 7.0);
  EXPECT_DOUBLE_EQ(scaleOf("take 7 steps forward", false), 2.0);  // a count of steps is no distance
  EXPECT_DOUBLE_EQ(scaleOf("take 7 steps forward", true), 7.0);
  EXPECT_DOUBLE_EQ(scaleOf("turn right 60", true), 2.0);
  EXPECT_DOUBLE_EQ(scaleOf("rotate clockwise 90", true), 2.0);
  EXPECT_DOUBLE_EQ(scaleOf("go forward 1", true), 2.0);  // the floor still holds
  EXPECT_DOUBLE_EQ(scaleOf("go forward 12", true), 12.0);
  EXPECT_DOUBLE_EQ(scaleOf("wait 90", true), 2.0);  // past 12, a bare count is no distance
  EXPECT_DOUBLE_EQ(scaleOf("go forward 3 m", true), 3.0);
}

// An untrained part-by-part model: the chaining is structure, not learning.
std::shared_ptr<DirectiveModel> partModel() {
  static const auto model = [] {
    training::TrainingConfig c = testing_support::tinyConfig(1);
    c.part_by_part = true;
    training::Trainer trainer(c, testing_support::smallDataset());
    return trainer.emaModel();
  }();
  return model;
}

TEST(CommandParts, ASequenceIsSampledPartByPartAndChained) {
  SampleOptions o;
  o.samples = 4;
  o.seed = 7;
  const MotionSamples m = partModel()->sample("turn left then move forward two meters", o);
  ASSERT_TRUE(m.ok()) << m.message;
  ASSERT_EQ(m.parts.size(), 2u) << m.standardized;
  EXPECT_EQ(m.parts.back().end, m.consensus.size());
  EXPECT_EQ(m.spread.size(), m.consensus.size());
  const std::size_t first = m.parts[0].end;
  ASSERT_GT(first, 0u);
  EXPECT_EQ(m.parts[0].final_pose, m.consensus[first - 1]);

  // The second part alone, re-anchored on the first part's end, is the chained tail.
  const PreparedCommand prepared = partModel()->prepare("turn left then move forward two meters");
  ASSERT_EQ(prepared.parts.size(), 2u);
  EXPECT_DOUBLE_EQ(prepared.parts[1].scale, 2.0);
  const std::vector<geometry::Path2> alone =
      partModel()->samplePart(prepared.parts[1], o, o.seed + 0x9E3779B97F4A7C15ull);
  ASSERT_EQ(alone.size(), 4u);
  for (std::size_t k = 0; k < m.samples.size(); ++k) ASSERT_GT(m.samples[k].size(), 0u);
  o.atld = false;
  const MotionSamples uncut = partModel()->sample("turn left then move forward two meters", o);
  const geometry::Pose2 joint = uncut.samples[0][21];  // part one's last pose, H = 22
  const geometry::Pose2 expected = geometry::compose(joint, alone[0].back());
  EXPECT_NEAR(uncut.samples[0].back().x, expected.x, 1e-4);
  EXPECT_NEAR(uncut.samples[0].back().y, expected.y, 1e-4);
  EXPECT_NEAR(uncut.samples[0].back().theta, expected.theta, 1e-4);
}

TEST(CommandParts, AWholeCommandModelSamplesOnePart) {
  const auto model = [] {
    training::Trainer trainer(testing_support::tinyConfig(1), testing_support::smallDataset());
    return trainer.emaModel();
  }();
  const MotionSamples m = model->sample("turn left then move forward two meters");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.parts.size(), 1u);
}

}  // namespace
}  // namespace s2t::dlm::model
