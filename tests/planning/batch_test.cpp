// A batch never dies of one line (issue 16, item 3): every line is answered in
// order with its own status, whatever its bytes, and a lost answer is reported.
#include "planning/batch.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/limits.h"

namespace s2t::planning {
namespace {

// A stand-in planner: "ok" for any line, a throw for "boom".
PlanResult fakePlan(const std::string& line) {
  if (line == "boom") throw std::runtime_error("the planner threw");
  PlanResult r;
  r.status = PlanStatus::kOk;
  r.command = line;
  return r;
}

std::vector<nlohmann::json> answers(const std::string& out) {
  std::vector<nlohmann::json> v;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) v.push_back(nlohmann::json::parse(line));
  return v;
}

TEST(Batch, EveryLineIsAnsweredInOrderWhateverItsBytes) {
  std::istringstream in("move forward\n\xff\xfe bad bytes\n\n   \nboom\r\nturn left");
  std::ostringstream out;
  const BatchSummary s = runBatch(in, &out, fakePlan);
  EXPECT_EQ(s.answered, 4u);
  EXPECT_FALSE(s.write_error || s.read_error || s.endless_line);
  const auto a = answers(out.str());
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0]["command"], "move forward");
  EXPECT_EQ(a[1]["command"], "\xEF\xBF\xBD\xEF\xBF\xBD bad bytes");
  EXPECT_EQ(a[2]["status"], "bad request");
  EXPECT_NE(a[2]["error"].get<std::string>().find("line 5"), std::string::npos);
  EXPECT_EQ(a[3]["command"], "turn left");
}

TEST(Batch, AnOverlongLineIsABadRequestAndTheNextLineIsRead) {
  const std::string longest(core::limits::kMaxBatchLineBytes, 'a');
  std::istringstream in(longest + "b\n" + longest + "\nmove forward\n");
  std::ostringstream out;
  const BatchSummary s = runBatch(in, &out, fakePlan);
  const auto a = answers(out.str());
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0]["status"], "bad request");
  EXPECT_NE(a[0]["error"].get<std::string>().find("longer than"), std::string::npos);
  EXPECT_EQ(a[1]["status"], "ok");  // exactly the limit is allowed
  EXPECT_EQ(a[2]["command"], "move forward");
  EXPECT_FALSE(s.endless_line);
}

TEST(Batch, AnEndlessLineEndsTheBatchWithoutFillingMemory) {
  std::istringstream in("move forward\n" + std::string(core::limits::kMaxBatchLineSkipBytes + 2 * 4096, '\0'));
  std::ostringstream out;
  const BatchSummary s = runBatch(in, &out, fakePlan);
  EXPECT_TRUE(s.endless_line);
  EXPECT_EQ(answers(out.str()).size(), 2u);  // the good line, then the endless one refused
}

// A stream whose every write fails, as /dev/full does.
class FullBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type) override { return traits_type::eof(); }
  std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
};

TEST(Batch, ALostAnswerIsReported) {
  std::istringstream in("move forward\nturn left\n");
  FullBuffer full;
  std::ostream out(&full);
  const BatchSummary s = runBatch(in, &out, fakePlan);
  EXPECT_TRUE(s.write_error);
}

TEST(Batch, TheLineReaderCountsLinesAndSkipsBlankOnes) {
  std::istringstream in("\n\na\r\n\nb");
  std::size_t n = 0;
  auto first = readBatchLine(in, n);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->text, "a");
  EXPECT_EQ(first->number, 3u);
  auto second = readBatchLine(in, n);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->number, 5u);
  EXPECT_FALSE(readBatchLine(in, n));
}

}  // namespace
}  // namespace s2t::planning
