// The delimited-text reader: lines (CRLF, an unterminated last line), each delimiter, detection,
// the finite-number parser and the "FILE:LINE: ..." error.
#include "fitting/core/delimited_text.hpp"

#include <gtest/gtest.h>

namespace chaserig {
namespace {

using Fields = std::vector<std::string>;

TEST(DelimitedText, SplitsLinesAndMarksAnUnterminatedLastOne) {
  const auto a = split_lines("a\r\nb\n\nc");
  EXPECT_EQ(a.lines, (Fields{"a", "b", "", "c"}));
  EXPECT_FALSE(a.last_complete);
  const auto b = split_lines("a\nb\n");
  EXPECT_EQ(b.lines, (Fields{"a", "b"}));
  EXPECT_TRUE(b.last_complete);
}

TEST(DelimitedText, SplitsFieldsByEachDelimiter) {
  EXPECT_EQ(split_fields("a\t b\t\t", Delimiter::kTab), (Fields{"a", " b", "", ""}));
  EXPECT_EQ(split_fields(" \"t\" , 1,,2 ", Delimiter::kComma), (Fields{"t", "1", "", "2"}));
  EXPECT_EQ(split_fields("1;2", Delimiter::kSemicolon), (Fields{"1", "2"}));
  EXPECT_EQ(split_fields("  1 \t 2  3 ", Delimiter::kWhitespace), (Fields{"1", "2", "3"}));
}

TEST(DelimitedText, DetectsTabThenCommaThenSemicolonElseWhitespace) {
  EXPECT_EQ(detect_delimiter("a,b\tc"), Delimiter::kTab);
  EXPECT_EQ(detect_delimiter("a;b,c"), Delimiter::kComma);
  EXPECT_EQ(detect_delimiter("a;b"), Delimiter::kSemicolon);
  EXPECT_EQ(detect_delimiter("a b"), Delimiter::kWhitespace);
}

TEST(DelimitedText, ParsesOnlyWholeFiniteNumbers) {
  double v = 0.0;
  EXPECT_TRUE(parse_finite_double("+1.5e-3", v));
  EXPECT_EQ(v, 1.5e-3);
  EXPECT_TRUE(parse_finite_double("-2", v));
  EXPECT_EQ(v, -2.0);
  for (const char* bad : {"", "n/a", "nan", "inf", "1.5x", " 1", "1,5"}) {
    EXPECT_FALSE(parse_finite_double(bad, v)) << bad;
  }
}

TEST(DelimitedText, LineErrorsNameFileAndLine) {
  const InputError e = line_error("data/points.csv", 7, "expected 6 numbers");
  EXPECT_STREQ(e.what(), "data/points.csv:7: expected 6 numbers");
}

}  // namespace
}  // namespace chaserig
