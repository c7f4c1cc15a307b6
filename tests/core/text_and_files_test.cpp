#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/bounded_read.h"
#include "core/utf8.h"

namespace s2t::core {
namespace {

TEST(Utf8, InvalidBytesAreCountedAndReplacedOneForOne) {
  EXPECT_EQ(invalidUtf8Bytes("move forward"), 0u);
  EXPECT_EQ(invalidUtf8Bytes("m\xc3\xa8tres"), 0u);  // "mètres"
  EXPECT_EQ(invalidUtf8Bytes("move \xff\xfe forward"), 2u);
  EXPECT_EQ(invalidUtf8Bytes("\xc0\xaf"), 2u);      // overlong '/'
  EXPECT_EQ(invalidUtf8Bytes("\xed\xa0\x80"), 3u);  // a surrogate
  EXPECT_EQ(toValidUtf8("a\xff"
                        "b"),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(toValidUtf8("m\xc3\xa8tres"), "m\xc3\xa8tres");
  EXPECT_EQ(invalidUtf8Bytes(toValidUtf8("\xff\xc3")), 0u);
}

TEST(Utf8, ASequenceGivesItsLengthAndCodePoint) {
  unsigned code = 0;
  EXPECT_EQ(utf8SequenceAt("a", 0, code), 1u);
  EXPECT_EQ(code, 0x61u);
  EXPECT_EQ(utf8SequenceAt("m\xc3\xa8", 1, code), 2u);  // è
  EXPECT_EQ(code, 0xE8u);
  EXPECT_EQ(utf8SequenceAt("\xe2\x80\x99", 0, code), 3u);  // right single quote
  EXPECT_EQ(code, 0x2019u);
  EXPECT_EQ(utf8SequenceAt("\xf0\x9f\x98\x80", 0, code), 4u);
  EXPECT_EQ(code, 0x1F600u);
  EXPECT_EQ(utf8SequenceAt("\xe2\x80", 0, code), 0u);  // cut short
  EXPECT_EQ(utf8SequenceAt("\xc0\xaf", 0, code), 0u);  // overlong
}

TEST(BoundedRead, AFileWithinTheLimitIsReadWhole) {
  const std::string path = testing::TempDir() + "/bounded.txt";
  std::ofstream(path) << "twelve bytes";
  std::string bytes;
  EXPECT_EQ(readBounded(path, 12, bytes), ReadOutcome::kOk);
  EXPECT_EQ(bytes, "twelve bytes");
  EXPECT_EQ(readBounded(path, 11, bytes), ReadOutcome::kTooLarge);
  EXPECT_TRUE(bytes.empty());
  std::remove(path.c_str());
}

TEST(BoundedRead, AnEndlessStreamADirectoryAndAMissingFileAreRefused) {
  std::string bytes;
  EXPECT_EQ(readBounded("/dev/zero", 1 << 20, bytes), ReadOutcome::kTooLarge);  // returns: it does not read forever
  EXPECT_EQ(readBounded(testing::TempDir(), 1 << 20, bytes), ReadOutcome::kCannotOpen);
  EXPECT_EQ(readBounded("/nonexistent/file", 1 << 20, bytes), ReadOutcome::kCannotOpen);
  EXPECT_NE(describe(ReadOutcome::kTooLarge, 5).find("larger than 5 bytes"), std::string::npos);
}

}  // namespace
}  // namespace s2t::core
