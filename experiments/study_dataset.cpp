// participants.tsv, session labels, scans.tsv and protocol copies, each file written atomically.
#include "experiments/study_dataset.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <stdexcept>

#include "fitting/core/delimited_text.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kColumns = {"participant_id", "age", "sex", "handedness"};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Table read_participants(const fs::path& file) {
  Table t;
  if (!fs::exists(file)) {
    t.header = kColumns;
    return t;
  }
  const TextLines lines = read_lines(file);
  for (std::size_t i = 0; i < lines.lines.size(); ++i) {
    if (lines.lines[i].empty()) continue;
    auto f = split_fields(lines.lines[i], Delimiter::kTab);
    if (t.header.empty()) {
      t.header = f;
    } else {
      f.resize(t.header.size(), "n/a");
      t.rows.push_back(f);
    }
  }
  // Our columns always, after those already there.
  for (const auto& c : kColumns) {
    if (std::find(t.header.begin(), t.header.end(), c) == t.header.end()) {
      t.header.push_back(c);
      for (auto& r : t.rows) r.push_back("n/a");
    }
  }
  return t;
}

std::size_t column(const Table& t, const std::string& name) {
  return static_cast<std::size_t>(std::find(t.header.begin(), t.header.end(), name) -
                                  t.header.begin());
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool is_number(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

}  // namespace

std::string sex_level(const std::string& text, const std::string& flag) {
  const std::string s = lower(text);
  if (s == "m" || s == "male") return "male";
  if (s == "f" || s == "female") return "female";
  if (s == "o" || s == "other") return "other";
  throw std::invalid_argument(flag + ": '" + text + "' is not male, female or other (M, F, O)");
}

std::string handedness_level(const std::string& text, const std::string& flag) {
  const std::string s = lower(text);
  if (s == "l" || s == "left") return "left";
  if (s == "r" || s == "right") return "right";
  if (s == "a" || s == "ambidextrous") return "ambidextrous";
  throw std::invalid_argument(flag + ": '" + text +
                              "' is not left, right or ambidextrous (L, R, A)");
}

bool participant_known(const fs::path& dataset, const std::string& subject) {
  const Table t = read_participants(dataset / "participants.tsv");
  for (const auto& r : t.rows) {
    if (r[0] != "sub-" + subject) continue;
    return r[column(t, "age")] != "n/a" && r[column(t, "sex")] != "n/a" &&
           r[column(t, "handedness")] != "n/a";
  }
  return false;
}

void record_participant(const fs::path& dataset, const std::string& subject, const Participant& p) {
  fs::create_directories(dataset);
  const fs::path file = dataset / "participants.tsv";
  Table t = read_participants(file);
  const std::string id = "sub-" + subject;
  auto row = std::find_if(t.rows.begin(), t.rows.end(), [&](const auto& r) { return r[0] == id; });
  if (row == t.rows.end()) {
    t.rows.push_back(std::vector<std::string>(t.header.size(), "n/a"));
    row = t.rows.end() - 1;
    (*row)[0] = id;
  }
  if (p.age) (*row)[column(t, "age")] = number_text(*p.age);
  if (p.sex) (*row)[column(t, "sex")] = *p.sex;
  if (p.handedness) (*row)[column(t, "handedness")] = *p.handedness;
  std::string text;
  auto add_line = [&](const std::vector<std::string>& r) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (k) text += '\t';
      text += r[k];
    }
    text += '\n';
  };
  add_line(t.header);
  for (const auto& r : t.rows) add_line(r);
  write_file_atomically(file, text);
  const fs::path sidecar = dataset / "participants.json";
  nlohmann::json j = fs::exists(sidecar) ? read_json_file(sidecar) : nlohmann::json::object();
  j["participant_id"] = {{"Description", "Subject label"}};
  j["age"] = {{"Description", "Age of the participant"}, {"Units", "year"}};
  j["sex"] = {{"Description", "Sex of the participant"},
              {"Levels", {{"male", "male"}, {"female", "female"}, {"other", "other"}}}};
  j["handedness"] = {
      {"Description", "Handedness of the participant"},
      {"Levels", {{"left", "left"}, {"right", "right"}, {"ambidextrous", "ambidextrous"}}}};
  write_json_atomically(sidecar, j);
}

std::string next_free_session(const fs::path& dataset, const std::string& subject) {
  for (int i = 1;; ++i) {
    char label[16];
    std::snprintf(label, sizeof label, "%02d", i);
    if (!fs::exists(dataset / ("sub-" + subject) / (std::string("ses-") + label))) return label;
  }
}

std::vector<std::string> subject_sessions(const fs::path& dataset, const std::string& subject) {
  std::vector<std::string> labels;
  const fs::path dir = dataset / ("sub-" + subject);
  if (!fs::is_directory(dir)) return labels;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.starts_with("ses-")) labels.push_back(name.substr(4));
  }
  std::sort(labels.begin(), labels.end(), [](const std::string& a, const std::string& b) {
    if (is_number(a) != is_number(b)) return is_number(a);
    if (is_number(a)) return std::stoull(a) < std::stoull(b);
    return a < b;
  });
  return labels;
}

void add_scan(const fs::path& session_dir, const std::string& prefix, const fs::path& motion_tsv,
              double started_unix_s) {
  const fs::path file = session_dir / (prefix + "_scans.tsv");
  std::string text = fs::exists(file) ? read_text_file(file) : "filename\tacq_time\n";
  const auto when = static_cast<std::time_t>(started_unix_s);
  std::tm tm{};
  gmtime_r(&when, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
  text += fs::relative(motion_tsv, session_dir).generic_string();
  text += '\t';
  text += stamp;
  text += '\n';
  write_file_atomically(file, text);
}

bool run_finished(const std::string& stop_reason) {
  for (const char* again : {"recording", "interrupted", "paused by", "study stopped", "ended by"}) {
    if (stop_reason.rfind(again, 0) == 0) return false;
  }
  return true;
}

fs::path protocol_copy(const fs::path& dataset, const std::string& subject,
                       const std::string& session) {
  return dataset / "code" / "chaserig" / ("sub-" + subject + "_ses-" + session + "_protocol.toml");
}

fs::path resolved_protocol_copy(const fs::path& dataset, const std::string& subject,
                                const std::string& session) {
  return dataset / "code" / "chaserig" /
         ("sub-" + subject + "_ses-" + session + "_protocol-resolved.toml");
}

}  // namespace chaserig::experiments
