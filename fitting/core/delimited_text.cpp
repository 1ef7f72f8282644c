// Line splitting, field splitting and number parsing for every delimited-text file we read.
#include "fitting/core/delimited_text.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace chaserig {

TextLines split_lines(std::string_view text) {
  TextLines out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const auto end = text.find('\n', pos);
    if (end == std::string_view::npos) {
      out.lines.emplace_back(text.substr(pos));
      out.last_complete = false;
      break;
    }
    std::string line(text.substr(pos, end - pos));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.lines.push_back(std::move(line));
    pos = end + 1;
  }
  return out;
}

TextLines read_lines(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return split_lines(text.str());
}

Delimiter detect_delimiter(std::string_view line) {
  if (line.find('\t') != std::string_view::npos) return Delimiter::kTab;
  if (line.find(',') != std::string_view::npos) return Delimiter::kComma;
  if (line.find(';') != std::string_view::npos) return Delimiter::kSemicolon;
  return Delimiter::kWhitespace;
}

LineReader::LineReader(const std::filesystem::path& path)
    : in_(path, std::ios::binary), block_(kBlock) {
  if (!in_) throw InputError(path.string() + ": cannot open for reading");
}

bool LineReader::refill() {
  if (at_end_) return false;
  in_.read(block_.data(), static_cast<std::streamsize>(kBlock));
  begin_ = 0;
  end_ = static_cast<std::size_t>(in_.gcount());
  at_end_ = end_ < kBlock;
  return end_ > 0;
}

bool LineReader::next(std::string_view& line) {
  carry_.clear();
  for (;;) {
    const char* from = block_.data() + begin_;
    const auto* newline = static_cast<const char*>(std::memchr(from, '\n', end_ - begin_));
    if (newline != nullptr) {
      const auto length = static_cast<std::size_t>(newline - from);
      begin_ += length + 1;
      if (carry_.empty()) {
        line = std::string_view(from, length);
      } else {
        carry_.append(from, length);
        line = carry_;
      }
      torn_ = false;
      ++line_number_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      return true;
    }
    carry_.append(from, end_ - begin_);
    begin_ = end_;
    if (!refill()) break;
  }
  if (carry_.empty()) return false;
  torn_ = true;  // the file ends inside this line
  ++line_number_;
  line = carry_;
  return true;
}

std::vector<std::string> split_fields(std::string_view line, Delimiter delimiter) {
  std::vector<std::string_view> views;
  split_fields(line, delimiter, views);
  return {views.begin(), views.end()};
}

void split_fields(std::string_view line, Delimiter delimiter, std::vector<std::string_view>& out) {
  out.clear();
  if (delimiter == Delimiter::kWhitespace) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
      out.emplace_back(line.substr(i, j - i));
      i = j;
    }
    return;
  }
  const char d = delimiter == Delimiter::kTab ? '\t' : delimiter == Delimiter::kComma ? ',' : ';';
  const bool trim = delimiter != Delimiter::kTab;
  std::size_t pos = 0;
  for (;;) {
    const auto end = line.find(d, pos);
    std::string_view f =
        line.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    if (trim) {
      const auto b = f.find_first_not_of(" \t\"");
      f = b == std::string_view::npos ? std::string_view{}
                                      : f.substr(b, f.find_last_not_of(" \t\"") - b + 1);
    }
    out.emplace_back(f);
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
}

bool parse_finite_double(std::string_view text, double& out) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

InputError line_error(const std::filesystem::path& file, std::size_t line,
                      const std::string& what) {
  return InputError(file.string() + ":" + std::to_string(line) + ": " + what);
}

}  // namespace chaserig
