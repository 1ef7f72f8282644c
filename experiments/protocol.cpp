// Protocol file parsing with toml++: each key checked against what it may be, errors naming the
// file, the line (toml++'s source positions) and the key.
#include "experiments/protocol.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

#include "acquisition/registry.hpp"
#include "calibration/calibration_file.hpp"
#include "calibration/display_geometry.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

namespace {

constexpr double kMaxSeconds = 7 * 24 * 3600.0;

[[noreturn]] void fail(const fs::path& file, const toml::source_region& where,
                       const std::string& key, const std::string& what) {
  std::string msg = file.string();
  msg += ':';
  msg += std::to_string(where.begin.line);
  msg += ": key '";
  msg += key;
  msg += "': ";
  msg += what;
  throw InputError(msg);
}

// Reads the keys of one table, each at most once, and refuses those nobody asked for.
class TableReader {
 public:
  TableReader(const fs::path& file, const toml::table& table, std::string prefix)
      : file_(file), table_(table), prefix_(std::move(prefix)) {}

  const toml::node* find(const std::string& key) {
    known_.push_back(key);
    return table_.get(key);
  }
  std::string key_name(const std::string& key) const { return prefix_ + key; }

  std::optional<std::string> text(const std::string& key) {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(file_, n->source(), key_name(key), "must be a string");
    return n->as_string()->get();
  }
  std::optional<double> number(const std::string& key, double lo, double hi, const char* range) {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    double v = 0.0;
    if (n->is_integer()) {
      v = static_cast<double>(n->as_integer()->get());
    } else if (n->is_floating_point()) {
      v = n->as_floating_point()->get();
    } else {
      fail(file_, n->source(), key_name(key), "must be a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream m;
      m << "must be " << range << " (got " << v << ")";
      fail(file_, n->source(), key_name(key), m.str());
    }
    return v;
  }
  std::optional<std::int64_t> integer(const std::string& key, std::int64_t lo, std::int64_t hi) {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    if (!n->is_integer()) fail(file_, n->source(), key_name(key), "must be a whole number");
    const std::int64_t v = n->as_integer()->get();
    if (v < lo || v > hi) {
      fail(file_, n->source(), key_name(key),
           "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + " (got " +
               std::to_string(v) + ")");
    }
    return v;
  }
  std::optional<bool> boolean(const std::string& key) {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    if (!n->is_boolean()) fail(file_, n->source(), key_name(key), "must be true or false");
    return n->as_boolean()->get();
  }
  // The first key of the table that no find() asked about.
  void refuse_unknown(const std::string& known_list) const {
    for (const auto& [k, v] : table_) {
      const std::string key(k.str());
      if (std::find(known_.begin(), known_.end(), key) == known_.end()) {
        fail(file_, v.source(), key_name(key), "unknown key (known: " + known_list + ")");
      }
    }
  }

 private:
  const fs::path& file_;
  const toml::table& table_;
  std::string prefix_;
  std::vector<std::string> known_;
};

// A path relative to the protocol file, which must be readable by `check` (its own message).
template <typename Check>
fs::path checked_path(const fs::path& file, const toml::table& top, const std::string& key,
                      const std::string& value, Check check) {
  fs::path p(value);
  if (p.is_relative()) p = fs::absolute(file).parent_path() / p;
  p = p.lexically_normal();
  try {
    check(p);
  } catch (const std::exception& e) {
    fail(file, top.get(key)->source(), key, e.what());
  }
  return p;
}

ProtocolBlock read_block(const fs::path& file, const toml::table& t, std::size_t index) {
  ProtocolBlock b;
  b.line = static_cast<int>(t.source().begin.line);
  TableReader r(file, t, "block[" + std::to_string(index + 1) + "].");
  const std::string known_task =
      "name, kind, instructions, duration_s, jumps, practice, min_interval_s, max_interval_s, "
      "margin_mm, target_mm, schedule, seed";
  const std::string known_break = "name, kind, message, min_s";
  const auto kind = r.text("kind");
  if (kind && *kind != "task" && *kind != "break") {
    fail(file, t.get("kind")->source(), r.key_name("kind"),
         "must be \"task\" or \"break\" (got \"" + *kind + "\")");
  }
  b.kind = kind == "break" ? BlockKind::Break : BlockKind::Task;
  b.name = r.text("name").value_or("block" + std::to_string(index + 1));
  if (b.name.empty() || b.name.find_first_of("\t\n\r") != std::string::npos) {
    fail(file, t.get("name")->source(), r.key_name("name"),
         "must be a non-empty name without tabs or line breaks");
  }
  if (b.kind == BlockKind::Break) {
    b.message = r.text("message").value_or("Take a break. Press Space to continue.");
    b.min_s = r.number("min_s", 0.0, kMaxSeconds, "from 0 to a week, s").value_or(0.0);
    r.refuse_unknown(known_break);
    return b;
  }
  b.instructions = r.text("instructions").value_or("");
  b.duration_s = r.number("duration_s", 0.001, kMaxSeconds, "over 0 and at most a week, s");
  if (auto j = r.integer("jumps", 1, 10'000'000)) b.jumps = static_cast<int>(*j);
  if (b.duration_s && b.jumps) {
    fail(file, t.get("jumps")->source(), r.key_name("jumps"), "give duration_s or jumps, not both");
  }
  b.practice = r.boolean("practice").value_or(false);
  b.min_interval_s = r.number("min_interval_s", 0.001, 3600.0, "over 0 and at most 3600, s");
  b.max_interval_s = r.number("max_interval_s", 0.001, 3600.0, "over 0 and at most 3600, s");
  if (b.min_interval_s && b.max_interval_s && *b.max_interval_s < *b.min_interval_s) {
    fail(file, t.get("max_interval_s")->source(), r.key_name("max_interval_s"),
         "must not be shorter than min_interval_s");
  }
  b.margin_mm = r.number("margin_mm", 0.0, 10000.0, "from 0 to 10000, mm");
  b.target_mm = r.number("target_mm", 0.1, 1000.0, "from 0.1 to 1000, mm");
  if (const auto schedule = r.text("schedule")) {
    if (*schedule != "random" && *schedule != "manual") {
      fail(file, t.get("schedule")->source(), r.key_name("schedule"),
           "must be \"random\" or \"manual\" (got \"" + *schedule + "\")");
    }
    b.manual = *schedule == "manual";
  }
  if (b.manual && b.jumps) {
    fail(file, t.get("jumps")->source(), r.key_name("jumps"),
         "a manual schedule has no jumps: give duration_s");
  }
  // Below 2^63, as fresh seeds are, so JSON readers holding signed 64-bit integers keep them.
  if (auto s = r.integer("seed", 0, INT64_MAX)) b.seed = static_cast<std::uint64_t>(*s);
  r.refuse_unknown(known_task);
  return b;
}

}  // namespace

Protocol load_protocol(const fs::path& file) {
  toml::table top;
  try {
    top = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::string msg = file.string();
    msg += ':';
    msg += std::to_string(e.source().begin.line);
    msg += ": ";
    msg += e.description();
    throw InputError(msg);
  }
  Protocol p;
  p.file = file;
  TableReader r(file, top, "");
  const auto device = r.text("device");
  if (!device) {
    throw InputError(file.string() + ":1: key 'device': missing (the device URI to record, e.g. " +
                     "device = \"sim:\")");
  }
  try {
    acquisition::resolve_device(*device);
  } catch (const std::exception& e) {
    fail(file, top.get("device")->source(), "device", e.what());
  }
  p.device = *device;
  if (const auto c = r.text("calibration")) {
    p.calibration = checked_path(file, top, "calibration", *c, [](const fs::path& f) {
      calibration::read_calibration(f.string());
    });
  }
  if (const auto d = r.text("display")) {
    p.display = checked_path(file, top, "display", *d,
                             [](const fs::path& f) { calibration::load_display(f); });
  }
  p.end_message = r.text("end_message").value_or("The study is over. Thank you!");
  const toml::node* blocks = r.find("block");
  if (!blocks) throw InputError(file.string() + ":1: key 'block': no [[block]] tables");
  const toml::array* list = blocks->as_array();
  if (!list || !list->is_array_of_tables()) {
    fail(file, blocks->source(), "block", "must be [[block]] tables");
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    ProtocolBlock b = read_block(file, *list->get(i)->as_table(), i);
    for (const auto& other : p.blocks) {
      if (other.name == b.name) {
        fail(file, list->get(i)->as_table()->source(), "block[" + std::to_string(i + 1) + "].name",
             "'" + b.name + "' is used twice");
      }
    }
    p.blocks.push_back(std::move(b));
  }
  bool any_task = false;
  for (const auto& b : p.blocks) any_task = any_task || b.kind == BlockKind::Task;
  if (!any_task) throw InputError(file.string() + ":1: key 'block': no task block to record");
  r.refuse_unknown("device, calibration, display, end_message, block");
  return p;
}

std::string resolved_protocol_toml(const Protocol& p) {
  toml::table top;
  top.insert("device", p.device);
  if (p.calibration) top.insert("calibration", p.calibration->string());
  if (p.display) top.insert("display", p.display->string());
  top.insert("end_message", p.end_message);
  toml::array blocks;
  for (const auto& b : p.blocks) {
    toml::table t;
    t.insert("name", b.name);
    if (b.kind == BlockKind::Break) {
      t.insert("kind", "break");
      t.insert("message", b.message);
      t.insert("min_s", b.min_s);
    } else {
      t.insert("kind", "task");
      if (!b.instructions.empty()) t.insert("instructions", b.instructions);
      if (b.duration_s) t.insert("duration_s", *b.duration_s);
      if (b.jumps) t.insert("jumps", *b.jumps);
      t.insert("practice", b.practice);
      if (b.min_interval_s) t.insert("min_interval_s", *b.min_interval_s);
      if (b.max_interval_s) t.insert("max_interval_s", *b.max_interval_s);
      if (b.margin_mm) t.insert("margin_mm", *b.margin_mm);
      if (b.target_mm) t.insert("target_mm", *b.target_mm);
      t.insert("schedule", b.manual ? "manual" : "random");
      if (b.seed) t.insert("seed", static_cast<std::int64_t>(*b.seed));
    }
    blocks.push_back(std::move(t));
  }
  top.insert("block", std::move(blocks));
  std::ostringstream out;
  out << "# " << p.file.string()
      << " as run: paths absolute, every seed resolved (chaserig run --protocol THIS_FILE)\n"
      << top << "\n";
  return out.str();
}

}  // namespace chaserig::experiments
