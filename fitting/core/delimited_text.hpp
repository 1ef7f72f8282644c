// The one reader of delimited text (session TSVs, imported CSVs, point tables): lines, one field
// splitter, one finite-number parser, and errors that name the file and line ("FILE:LINE: ...").
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "fitting/core/errors.hpp"

namespace chaserig {

// The lines of a text, without their "\n" or "\r\n". A text not ending in a newline has its last
// line marked incomplete: for a file being appended to, that line may be an interrupted write.
struct TextLines {
  std::vector<std::string> lines;  // lines[i] is line i + 1 in messages
  bool last_complete = true;
};
TextLines split_lines(std::string_view text);
// The same for a whole file; throws InputError "FILE: cannot open for reading".
TextLines read_lines(const std::filesystem::path& path);

// A file read line by line through one reused buffer, for files too long to hold as lines (an
// hour's motion.tsv): no allocation per line once the buffer has grown to the longest.
class LineReader {
 public:
  // Throws InputError "FILE: cannot open for reading".
  explicit LineReader(const std::filesystem::path& path);
  // The next line without its "\n" or "\r\n", valid until the next call; false at the end.
  bool next(std::string_view& line);
  // The number (from 1) of the line `next` gave last, for messages.
  std::size_t line_number() const { return line_number_; }
  // The line `next` gave last ended the file without a newline: for a file being appended to,
  // perhaps an interrupted write.
  bool torn() const { return torn_; }

 private:
  // Whole blocks, not std::getline: a line is then a view into the block, found by memchr (an
  // hour's motion.tsv read in about half the time). A line running past a block's end is
  // gathered in `carry_`.
  static constexpr std::size_t kBlock = 1 << 16;
  bool refill();
  std::ifstream in_;
  std::vector<char> block_;
  std::size_t begin_ = 0, end_ = 0;  // the block's unread bytes
  bool at_end_ = false;              // the file has no more blocks
  std::string carry_;
  std::size_t line_number_ = 0;
  bool torn_ = false;
};

enum class Delimiter { kTab, kComma, kSemicolon, kWhitespace };

// The first of tab, comma and semicolon that the line holds, else whitespace.
Delimiter detect_delimiter(std::string_view line);

// The fields of one line. kTab is strict TSV (BIDS): every tab separates, fields are kept as they
// are. kComma and kSemicolon: every delimiter separates (empty fields kept), and each field is
// trimmed of blanks and double quotes, as spreadsheets and other tools write them. kWhitespace:
// runs of blanks and tabs separate, so there are no empty fields.
std::vector<std::string> split_fields(std::string_view line, Delimiter delimiter);
// The same into `fields` (cleared first), as views into `line`: no allocation per line once
// `fields` has grown, for the long files.
void split_fields(std::string_view line, Delimiter delimiter,
                  std::vector<std::string_view>& fields);

// A finite decimal number taking the whole text (an optional leading '+' allowed); false for
// anything else, "nan" and "inf" included. The same in every locale (std::from_chars).
bool parse_finite_double(std::string_view text, double& out);

// InputError "FILE:LINE: what", for a problem on line `line` (from 1) of `file`.
InputError line_error(const std::filesystem::path& file, std::size_t line, const std::string& what);

}  // namespace chaserig
