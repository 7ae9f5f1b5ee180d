// The checked conversion of command-line numbers and the one-line error messages.
#include "option_values.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <string>

#include "error_line.h"

namespace {

using namespace tamp::apps;

TEST(ParseInteger, TakesDigitsInRangeOnly) {
  std::string error;
  EXPECT_EQ(parseInteger("7", 1, 10, error), 7u);
  EXPECT_EQ(parseInteger("18446744073709551615", 0, UINT64_MAX, error), UINT64_MAX);
  for (const char* bad : {"", "-1", "+1", " 1", "1 ", "1e3", "0x10", "11", "0", "4294967297",
                          "18446744073709551616", "1.0", "nan"}) {
    error.clear();
    EXPECT_FALSE(parseInteger(bad, 1, 10, error)) << bad;
    EXPECT_EQ(error, std::string("'") + bad + "': expected an integer from 1 to 10") << bad;
  }
}

TEST(ParseReal, RefusesNanInfinityAndOutOfRange) {
  std::string error;
  EXPECT_DOUBLE_EQ(*parseReal("0.5", 0, 1, error), 0.5);
  EXPECT_DOUBLE_EQ(*parseReal("1e-3", 0, 1, error), 0.001);
  for (const char* bad : {"nan", "inf", "-inf", "1.5", "-0.1", "1e400", "", "0.5s", " 0.5"})
    EXPECT_FALSE(parseReal(bad, 0, 1, error)) << bad;
  EXPECT_FALSE(parseReal("-1", 0, DBL_MAX, error));
  // The range reads as a person writes it, not as 309 digits.
  EXPECT_EQ(error, "'-1': expected a number from 0 to 1.7976931348623157e+308");
}

TEST(ParseMemorySize, SuffixesAndTheOneTerabyteCap) {
  std::string error;
  EXPECT_EQ(parseMemorySize("4G", error), std::uint64_t{4} << 30);
  EXPECT_EQ(parseMemorySize("512m", error), std::uint64_t{512} << 20);
  EXPECT_EQ(parseMemorySize("1.5K", error), 1536u);
  EXPECT_EQ(parseMemorySize("1T", error), kMaxMemoryBytes);
  for (const char* bad : {"1e30G", "2T", "0", "0.1", "-1G", "nanG", "4GB", "G", ""})
    EXPECT_FALSE(parseMemorySize(bad, error)) << bad;
  EXPECT_NE(error.find("from 1 byte to 1T"), std::string::npos) << error;
}

TEST(ParseShard, KOfNWithNothingElse) {
  std::string error;
  const auto s = parseShard("2/8", 100, error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->k, 2u);
  EXPECT_EQ(s->n, 8u);
  for (const char* bad : {"1/-2", "1/2x", "1/2/3", "3/2", "0/2", "1/0", "1/101", "12", "/", ""})
    EXPECT_FALSE(parseShard(bad, 100, error)) << bad;
  EXPECT_EQ(error, "'': expected k/n with 1 <= k <= n <= 100");
}

TEST(ErrorLine, LongTokensAreCutAndLineBreaksBecomeBlanks) {
  const std::string token(5'000'000, 'x');
  const std::string cut = cutLongTokens("a.pddl:1:2: unknown name " + token + " here\nnext");
  EXPECT_LT(cut.size(), 200u);
  EXPECT_EQ(cut.find('\n'), std::string::npos);
  EXPECT_NE(cut.find("a.pddl:1:2: unknown name xxxx"), std::string::npos) << cut;
  EXPECT_NE(cut.find("(5000000 characters) here next"), std::string::npos) << cut;
  EXPECT_EQ(cutLongTokens("short message kept as it is"), "short message kept as it is");
  EXPECT_NE(
      cutLongTokens("--planner " + token + ": expected").find("(5000000 characters): expected"),
      std::string::npos);
}

}  // namespace
