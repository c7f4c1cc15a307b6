// Speech in, trajectory out: a recording made at test time goes through the front end and
// the same planner as typed text.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dlm/model/directive_model.h"
#include "planning/planner.h"
#include "speech/listener.h"
#include "test_audio.h"

namespace s2t {
namespace {

using speech::testing::operator+;

const planning::Planner& freeSpacePlanner() {
  static const planning::Planner planner(
      nullptr, dlm::model::DirectiveModel::load(std::string(S2T_SOURCE_DIR) + "/" + dlm::model::kDefaultModelFile));
  return planner;
}

speech::Listener listener() {
  speech::RecognizerConfig c;
  c.language_model = std::string(S2T_SOURCE_DIR) + "/" + speech::kDefaultLanguageModel;
  c.dictionary = std::string(S2T_SOURCE_DIR) + "/" + speech::kDefaultDictionary;
  return speech::Listener(std::make_shared<const speech::Recognizer>(c));
}

planning::PlanResult planSpoken(const speech::Audio& audio, const planning::Planner& planner) {
  const auto heard = listener().hearCommand(audio);
  planning::PlanQuery q;
  q.command = heard ? heard->transcript.text : "";
  q.heard = planning::HeardCommand{heard ? heard->transcript.confidence : 0.0};
  q.seed = 1;
  return planner.plan(q);
}

TEST(SpokenPlan, MoveForwardThreeMetersEndsWithinTenCentimetres) {
  const auto audio = speech::testing::silence(0.5) + speech::testing::say("move forward three meters");
  const planning::PlanResult r = planSpoken(audio, freeSpacePlanner());
  ASSERT_TRUE(r.ok()) << planning::toString(r.status) << ": " << r.error;
  ASSERT_TRUE(r.transcript.has_value());
  EXPECT_EQ(*r.transcript, "move forward three meters");
  ASSERT_TRUE(r.transcript_confidence.has_value());
  const geometry::Pose2 end = r.path.back();
  EXPECT_LT(std::hypot(end.x - 3.0, end.y), 0.10) << end.x << ", " << end.y;
  EXPECT_LT(std::abs(end.theta), 10.0 * M_PI / 180.0);
}

TEST(SpokenPlan, SilenceAndNoiseGiveNoSpeechAndNoMotion) {
  for (const auto& audio : {speech::testing::silence(2.0), speech::testing::pinkNoise(3.0, 0.3)}) {
    const planning::PlanResult r = planSpoken(audio, freeSpacePlanner());
    EXPECT_EQ(r.status, planning::PlanStatus::kNoSpeech) << planning::toString(r.status);
    EXPECT_TRUE(r.path.empty());
    EXPECT_TRUE(r.samples.empty());
  }
}

TEST(SpokenPlan, AStreamOfThreeUtterancesGivesThreePlans) {
  namespace t = speech::testing;
  const speech::Audio stream = t::silence(0.8) + t::say("turn left") + t::silence(1.5) +
                               t::say("go forward two meters", "awb") + t::silence(1.5) +
                               t::say("move back one meter", "rms") + t::silence(1.0);
  speech::Listener l = listener();
  std::vector<speech::HeardUtterance> heard;
  for (std::size_t at = 0; at < stream.samples.size(); at += 1600)
    for (auto& h : l.feed(stream.samples.data() + at, std::min<std::size_t>(1600, stream.samples.size() - at)))
      heard.push_back(std::move(h));
  for (auto& h : l.finish()) heard.push_back(std::move(h));
  ASSERT_EQ(heard.size(), 3u);
  // Chained as a session would: each plan starts where the last one ended.
  geometry::Pose2 at;
  std::string said;
  for (const speech::HeardUtterance& h : heard) {
    said += "\"" + h.transcript.text + "\" ";
    planning::PlanQuery q;
    q.command = h.transcript.text;
    q.heard = planning::HeardCommand{h.transcript.confidence};
    q.start = at;
    q.seed = 1;
    const planning::PlanResult r = freeSpacePlanner().plan(q);
    ASSERT_TRUE(r.ok()) << h.transcript.text << ": " << planning::toString(r.status) << " " << r.error;
    at = r.path.back();
  }
  // Left (90 deg), 2 m ahead (now +y), 1 m back (-y): (0, 1, 90 deg), within the DLM's accuracy.
  EXPECT_LT(std::hypot(at.x, at.y - 1.0), 0.3) << at.x << ", " << at.y << " after " << said;
}

TEST(SpokenPlan, ALowConfidenceTranscriptIsAskedToBeRepeated) {
  planning::PlannerOptions strict;
  strict.min_transcript_confidence = 0.9;
  const planning::Planner planner(
      nullptr, dlm::model::DirectiveModel::load(std::string(S2T_SOURCE_DIR) + "/" + dlm::model::kDefaultModelFile),
      strict);
  planning::PlanQuery q;
  q.command = "move forward three meters";
  q.heard = planning::HeardCommand{0.2};
  const planning::PlanResult r = planner.plan(q);
  EXPECT_EQ(r.status, planning::PlanStatus::kAskToRepeat);
  EXPECT_TRUE(r.path.empty());
  EXPECT_NE(r.error.find("say it again"), std::string::npos) << r.error;
  // The same words typed, or heard surely enough, move.
  q.heard = planning::HeardCommand{0.95};
  EXPECT_TRUE(planner.plan(q).ok());
  q.heard.reset();
  EXPECT_TRUE(planner.plan(q).ok());
}

}  // namespace
}  // namespace s2t
