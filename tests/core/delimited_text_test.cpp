// The delimited-text reader: lines (CRLF, an unterminated last line, lines across the block
// reader's blocks), each delimiter, detection, the finite-number parser and the "FILE:LINE: ..."
// error.
#include "fitting/core/delimited_text.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <utility>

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

// The lines LineReader gives for a file holding `text`, each with whether it was torn.
std::vector<std::pair<std::string, bool>> read_all(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("chaserig_lines_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(path, std::ios::binary) << text;
  std::vector<std::pair<std::string, bool>> out;
  LineReader reader(path);
  for (std::string_view line; reader.next(line);) {
    out.emplace_back(std::string(line), reader.torn());
    EXPECT_EQ(reader.line_number(), out.size());
  }
  std::filesystem::remove(path);
  return out;
}

TEST(DelimitedText, LineReaderGivesLinesAsSplitLinesDoes) {
  using Lines = std::vector<std::pair<std::string, bool>>;
  EXPECT_EQ(read_all(""), Lines{});
  EXPECT_EQ(read_all("\n"), (Lines{{"", false}}));
  EXPECT_EQ(read_all("a\r\nb\n\nc"), (Lines{{"a", false}, {"b", false}, {"", false}, {"c", true}}));
  // A torn last line keeps its '\r': it may be half of a "\r\n".
  EXPECT_EQ(read_all("a\nb\r"), (Lines{{"a", false}, {"b\r", true}}));
}

// The reader takes the file in blocks of 64 KiB: lines crossing a block's end, one longer than
// several blocks, and a "\r\n" split between two blocks come out whole.
TEST(DelimitedText, LineReaderJoinsLinesAcrossItsBlocks) {
  std::string text;
  std::vector<std::string> expected;
  for (int i = 0; text.size() < 300000; ++i) {
    std::string line =
        std::to_string(i) + "\t" + std::string(static_cast<std::size_t>(i % 97), 'x');
    if (i == 500) line = std::string(200000, 'y');  // three blocks long
    expected.push_back(line);
    text += line + (i % 3 == 0 ? "\r\n" : "\n");
  }
  // A "\r\n" astride the first block's end.
  const std::size_t block = std::size_t{1} << 16;
  std::string split = std::string(block - 1, 'z') + "\r\nend\n";
  const auto lines = read_all(text + split);
  ASSERT_EQ(lines.size(), expected.size() + 2);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(lines[i].first, expected[i]) << "line " << i + 1;
    EXPECT_FALSE(lines[i].second);
  }
  const auto alone = read_all(split);
  ASSERT_EQ(alone.size(), 2u);
  EXPECT_EQ(alone[0].first, std::string(block - 1, 'z'));
  EXPECT_EQ(alone[1].first, "end");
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
