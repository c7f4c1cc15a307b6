// Command set files: what a row means, which files are refused and how the error reads, and
// that scoring a set counts each row into its kind and parts.

#include "dlm/training/command_set.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>

#include "dlm/tiny_training.h"
#include "dlm/training/evaluation.h"
#include "dlm/training/trainer.h"

namespace s2t::dlm::training {
namespace {

const std::string kHeader = "command\tx_m\ty_m\ttheta_deg\tparts\tkind\n";

// A private file per test: tests of this binary may run side by side (ctest -j).
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "command_set_" + std::to_string(::getpid()) + "_" + name + ".tsv";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string errorOf(const std::string& name, const std::string& text) {
  const std::string path = writeTemp(name, text);
  try {
    readCommandSet(path);
  } catch (const CommandSetError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;  // names the file first
    return what;
  }
  ADD_FAILURE() << name << " was accepted";
  return "";
}

TEST(CommandSet, ARowIsReadWithItsLineAndTheHeadingInRadians) {
  const std::string path = writeTemp("good", kHeader +
                                                 "move forward five meters\t5\t0\t0\t1\tforward\r\n"
                                                 "\n"
                                                 "turn left and go forward 2 m\t0\t+2\t90\t2\tsequence\n"
                                                 "I'm behind you 3 meters\t-3\t0\t-180.0\t1\timplicit goal\n");
  const CommandSet set = readCommandSet(path);
  EXPECT_EQ(set.source, path);
  ASSERT_EQ(set.cases.size(), 3u);
  EXPECT_EQ(set.cases[0].command, "move forward five meters");
  EXPECT_EQ(set.cases[0].expected, (geometry::Pose2{5, 0, 0}));
  EXPECT_EQ(set.cases[0].kind, "forward");  // the Windows line end is dropped
  EXPECT_EQ(set.cases[0].line, 2u);
  EXPECT_EQ(set.cases[1].line, 4u);  // the blank line is skipped but counted
  EXPECT_EQ(set.cases[1].parts, 2);
  EXPECT_DOUBLE_EQ(set.cases[1].expected.y, 2.0);
  EXPECT_DOUBLE_EQ(set.cases[1].expected.theta, M_PI / 2);
  EXPECT_DOUBLE_EQ(set.cases[2].expected.theta, -M_PI);
  EXPECT_EQ(set.cases[2].kind, "implicit goal");
}

TEST(CommandSet, BadFilesNameTheFileAndTheLine) {
  EXPECT_NE(errorOf("empty", "").find("empty"), std::string::npos);
  EXPECT_NE(errorOf("header_only", kHeader).find("no command"), std::string::npos);
  EXPECT_NE(errorOf("no_header", "go left\t0\t1\t90\t1\tleft\n").find("line 1: the header"), std::string::npos);
  const std::string missing = errorOf("missing_column", kHeader + "stop\t0\t0\t0\t1\tstop\ngo left\t0\t1\t90\t1\n");
  EXPECT_NE(missing.find("line 3: expected 6 tab-separated fields, found 5"), std::string::npos) << missing;
  EXPECT_NE(errorOf("extra", kHeader + "stop\t0\t0\t0\t1\tstop\tx\n").find("found 7"), std::string::npos);
  const std::string word = errorOf("word", kHeader + "go left\tzero\t1\t90\t1\tleft\n");
  EXPECT_NE(word.find("line 2: x_m is not a number: 'zero'"), std::string::npos) << word;
  EXPECT_NE(errorOf("unit", kHeader + "go left\t0\t1 m\t90\t1\tleft\n").find("y_m is not a number"), std::string::npos);
  EXPECT_NE(errorOf("nan", kHeader + "go left\t0\t1\tnan\t1\tleft\n").find("theta_deg is not finite"),
            std::string::npos);
  EXPECT_NE(errorOf("inf", kHeader + "go left\tinf\t1\t90\t1\tleft\n").find("x_m is not finite"), std::string::npos);
  EXPECT_NE(errorOf("parts", kHeader + "go left\t0\t1\t90\t0\tleft\n").find("parts is not an integer"),
            std::string::npos);
  EXPECT_NE(errorOf("no_command", kHeader + "\t0\t1\t90\t1\tleft\n").find("line 2: the command is empty"),
            std::string::npos);
  EXPECT_NE(errorOf("no_kind", kHeader + "go left\t0\t1\t90\t1\t\n").find("the kind is empty"), std::string::npos);
  EXPECT_THROW(readCommandSet(::testing::TempDir() + "no_such_command_set.tsv"), CommandSetError);
}

TEST(CommandSetEvaluation, EveryRowIsCountedInItsKindAndPartsAndSameSeedSameResult) {
  static Trainer trainer(testing_support::tinyConfig(1), testing_support::smallDataset());
  const auto model = trainer.emaModel();
  const CommandSet set = parseCommandSet(kHeader +
                                             "banana purple\t1\t0\t0\t1\tnonsense\n"
                                             "move forward two meters\t2\t0\t0\t1\tforward\n"
                                             "turn left then go forward 1 m\t0\t1\t90\t2\tsequence\n"
                                             "go forward 3 m\t3\t0\t0\t1\tforward\n",
                                         "<test>");
  EvaluationOptions o;
  o.sampling.samples = 2;
  o.sampling.ddim_steps = 2;
  const CommandSetResult r = evaluateCommandSet(*model, set, o);
  ASSERT_EQ(r.commands, 4u);
  ASSERT_EQ(r.per_command.size(), 4u);
  EXPECT_TRUE(r.per_command[0].refused);
  EXPECT_GE(r.refused, 1u);
  EXPECT_EQ(r.per_command[0].reached, geometry::Pose2{});  // a refusal never moved
  EXPECT_DOUBLE_EQ(r.per_command[0].final_error, 1.0);
  EXPECT_EQ(r.per_command[2].line, 4u);
  EXPECT_FALSE(r.per_command[1].standardized.empty());
  ASSERT_EQ(r.by_kind.size(), 3u);  // in order of first appearance
  EXPECT_EQ(r.by_kind[0].bin, "nonsense");
  EXPECT_EQ(r.by_kind[0].refused, 1u);
  EXPECT_EQ(r.by_kind[1].bin, "forward");
  EXPECT_EQ(r.by_kind[1].commands, 2u);
  ASSERT_EQ(r.by_parts.size(), 2u);
  EXPECT_EQ(r.by_parts[0].bin, "1");
  EXPECT_EQ(r.by_parts[0].commands, 3u);
  EXPECT_EQ(r.by_parts[1].bin, "2");
  const CommandSetResult again = evaluateCommandSet(*model, set, o);
  for (std::size_t i = 0; i < r.per_command.size(); ++i)
    EXPECT_EQ(r.per_command[i].reached, again.per_command[i].reached);
  o.limit = 1;
  o.stride = 2;
  o.corruption = synthetic::CorruptionKind::kPaperMixedSpeaker;
  const CommandSetResult slice = evaluateCommandSet(*model, set, o);
  ASSERT_EQ(slice.commands, 1u);
  EXPECT_NE(slice.per_command[0].text, "banana purple");  // words of another row were mixed in
}

}  // namespace
}  // namespace s2t::dlm::training
