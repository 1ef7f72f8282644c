// The report-descriptor item parser: short items (main, global, local) with the global stack,
// long items skipped, each main item expanded into fields at their bit offsets.
#include "acquisition/hid/hid_descriptor.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "fitting/core/errors.hpp"

namespace chaserig::acquisition::hid {
namespace {

// Bounds that no real device comes near, so a hostile descriptor cannot exhaust memory.
constexpr std::uint32_t kMaxReportBits = 8u * 65536u;
constexpr std::size_t kMaxFields = 65536;
constexpr std::size_t kMaxUsages = 65536;
constexpr std::size_t kMaxDepth = 64;

struct Globals {
  std::uint16_t usage_page = 0;
  std::int32_t logical_min = 0, logical_max = 0;
  std::int32_t physical_min = 0, physical_max = 0;
  std::uint32_t logical_max_unsigned = 0;  // for a maximum that only fits unsigned
  std::uint32_t logical_max_bytes = 0;
  int unit_exponent = 0;
  std::uint32_t unit = 0;
  std::uint32_t report_size = 0, report_count = 0;
  std::uint8_t report_id = 0;
};

[[noreturn]] void refuse(std::size_t offset, const std::string& what) {
  throw InputError("HID report descriptor: " + what + " (item at byte " + std::to_string(offset) +
                   ")");
}

std::int32_t sign_extended(std::uint32_t v, std::uint32_t bytes) {
  if (bytes == 1) return static_cast<std::int8_t>(v);
  if (bytes == 2) return static_cast<std::int16_t>(v);
  return static_cast<std::int32_t>(v);
}

class Parser {
 public:
  explicit Parser(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  Descriptor run() {
    std::size_t i = 0;
    while (i < bytes_.size()) {
      const std::uint8_t prefix = bytes_[i];
      if (prefix == 0xFE) {  // long item: size, tag, data; no standard meaning, so skipped
        if (i + 3 > bytes_.size()) refuse(i, "long item past the end");
        const std::size_t size = bytes_[i + 1];
        if (i + 3 + size > bytes_.size()) refuse(i, "long item past the end");
        i += 3 + size;
        continue;
      }
      const std::uint32_t size = (prefix & 3u) == 3u ? 4u : (prefix & 3u);
      if (i + 1 + size > bytes_.size()) refuse(i, "item data past the end");
      std::uint32_t data = 0;
      for (std::uint32_t b = 0; b < size; ++b) {
        data |= static_cast<std::uint32_t>(bytes_[i + 1 + b]) << (8 * b);
      }
      offset_ = i;
      item((prefix >> 2) & 3u, prefix >> 4, data, size);
      i += 1 + size;
    }
    if (!open_.empty()) refuse(bytes_.size(), "collection not closed at the end");
    if (!stack_.empty()) refuse(bytes_.size(), "push without pop at the end");
    return std::move(out_);
  }

 private:
  void item(std::uint32_t type, std::uint32_t tag, std::uint32_t data, std::uint32_t size) {
    switch (type) {
      case 0:
        main_item(tag, data);
        break;
      case 1:
        global_item(tag, data, size);
        break;
      case 2:
        local_item(tag, data, size);
        break;
      default:
        refuse(offset_, "reserved item type");
    }
  }

  void main_item(std::uint32_t tag, std::uint32_t data) {
    switch (tag) {
      case 0x8:
        add_fields(ReportKind::Input, data);
        break;
      case 0x9:
        add_fields(ReportKind::Output, data);
        break;
      case 0xB:
        add_fields(ReportKind::Feature, data);
        break;
      case 0xA: {
        if (open_.size() >= kMaxDepth) refuse(offset_, "collections nested too deep");
        Collection c;
        c.type = static_cast<std::uint8_t>(data);
        c.usage = usages_.empty() ? (usage_min_ ? *usage_min_ : 0) : usages_.front();
        c.parent = open_.empty() ? -1 : open_.back();
        out_.collections.push_back(c);
        open_.push_back(static_cast<int>(out_.collections.size() - 1));
        break;
      }
      case 0xC:
        if (open_.empty()) refuse(offset_, "end collection without a collection");
        open_.pop_back();
        break;
      default:
        refuse(offset_, "unknown main item tag " + std::to_string(tag));
    }
    clear_locals();
  }

  void global_item(std::uint32_t tag, std::uint32_t data, std::uint32_t size) {
    switch (tag) {
      case 0x0:
        g_.usage_page = static_cast<std::uint16_t>(data);
        break;
      case 0x1:
        g_.logical_min = sign_extended(data, size);
        break;
      case 0x2:
        g_.logical_max = sign_extended(data, size);
        g_.logical_max_unsigned = data;
        g_.logical_max_bytes = size;
        break;
      case 0x3:
        g_.physical_min = sign_extended(data, size);
        break;
      case 0x4:
        g_.physical_max = sign_extended(data, size);
        break;
      case 0x5:  // a 4-bit two's complement nibble, as devices write it; wider values as signed
        g_.unit_exponent = data <= 0xF
                               ? (data >= 8 ? static_cast<int>(data) - 16 : static_cast<int>(data))
                               : sign_extended(data, size);
        break;
      case 0x6:
        g_.unit = data;
        break;
      case 0x7:
        if (data > 32 * 8) refuse(offset_, "report size " + std::to_string(data) + " bits");
        g_.report_size = data;
        break;
      case 0x8:
        if (data == 0 || data > 255) refuse(offset_, "report id " + std::to_string(data));
        if (unnumbered_items_) refuse(offset_, "report id after items that had none");
        g_.report_id = static_cast<std::uint8_t>(data);
        out_.numbered = true;
        break;
      case 0x9:
        if (data > 65535) refuse(offset_, "report count " + std::to_string(data));
        g_.report_count = data;
        break;
      case 0xA:
        if (stack_.size() >= kMaxDepth) refuse(offset_, "push nested too deep");
        stack_.push_back(g_);
        break;
      case 0xB:
        if (stack_.empty()) refuse(offset_, "pop without push");
        g_ = stack_.back();
        stack_.pop_back();
        break;
      default:
        refuse(offset_, "unknown global item tag " + std::to_string(tag));
    }
  }

  // A usage of 1 or 2 bytes takes the usage page in force where it is declared.
  Usage extended(std::uint32_t data, std::uint32_t size) const {
    return size == 4 ? data : usage(g_.usage_page, static_cast<std::uint16_t>(data));
  }

  void local_item(std::uint32_t tag, std::uint32_t data, std::uint32_t size) {
    switch (tag) {
      case 0x0:
        if (usages_.size() >= kMaxUsages) refuse(offset_, "too many usages");
        usages_.push_back(extended(data, size));
        break;
      case 0x1:
        usage_min_ = extended(data, size);
        break;
      case 0x2: {
        if (!usage_min_) refuse(offset_, "usage maximum without a usage minimum");
        const Usage max = extended(data, size);
        if (max < *usage_min_) refuse(offset_, "usage maximum below the minimum");
        if (max - *usage_min_ >= kMaxUsages - usages_.size()) refuse(offset_, "too many usages");
        for (Usage u = *usage_min_; u <= max; ++u) usages_.push_back(u);
        usage_min_.reset();
        break;
      }
      default:  // designators, strings, delimiters: no bearing on the layout
        break;
    }
  }

  void clear_locals() {
    usages_.clear();
    usage_min_.reset();
  }

  void add_fields(ReportKind kind, std::uint32_t flags) {
    if (g_.report_id == 0) unnumbered_items_ = true;
    std::int32_t lmin = g_.logical_min, lmax = g_.logical_max;
    // A maximum written in too few bytes reads negative; with a non-negative minimum the device
    // meant it unsigned (0..255 written as 25 ff), as every host reads it.
    if (lmax < lmin && lmin >= 0 && g_.logical_max_bytes < 4) {
      lmax = static_cast<std::int32_t>(g_.logical_max_unsigned);
    }
    std::uint32_t& bits = report_bits(kind, g_.report_id);
    const std::uint64_t total = static_cast<std::uint64_t>(g_.report_size) * g_.report_count;
    if (bits + total > kMaxReportBits) refuse(offset_, "report longer than 64 KiB");
    const bool constant = (flags & 1u) != 0;
    const bool variable = (flags & 2u) != 0;
    const bool relative = (flags & 4u) != 0;
    if (g_.report_size == 0 || g_.report_count == 0) return;
    if (out_.fields.size() + g_.report_count > kMaxFields) refuse(offset_, "too many fields");
    for (std::uint32_t n = 0; n < g_.report_count; ++n) {
      Field f;
      f.kind = kind;
      f.report_id = g_.report_id;
      f.bit_offset = bits + n * g_.report_size;
      f.bit_size = g_.report_size;
      // A variable item takes one usage per value, the last repeating; an array none of ours.
      if (variable && !usages_.empty()) {
        f.usage = usages_[std::min<std::size_t>(n, usages_.size() - 1)];
      }
      f.constant = constant;
      f.variable = variable;
      f.relative = relative;
      f.logical_min = lmin;
      f.logical_max = lmax;
      f.physical_min = g_.physical_min;
      f.physical_max = g_.physical_max;
      f.unit = g_.unit;
      f.unit_exponent = g_.unit_exponent;
      f.collection = open_.empty() ? -1 : open_.back();
      out_.fields.push_back(f);
    }
    bits += static_cast<std::uint32_t>(total);
  }

  std::uint32_t& report_bits(ReportKind kind, std::uint8_t id) {
    for (auto& r : out_.reports) {
      if (r.kind == kind && r.report_id == id) return r.bits;
    }
    out_.reports.push_back({kind, id, 0});
    return out_.reports.back().bits;
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t offset_ = 0;
  Descriptor out_;
  Globals g_;
  std::vector<Globals> stack_;
  std::vector<int> open_;
  std::vector<Usage> usages_;
  std::optional<Usage> usage_min_;
  bool unnumbered_items_ = false;
};

}  // namespace

std::size_t Descriptor::report_bytes(ReportKind kind, std::uint8_t id) const {
  for (const auto& r : reports) {
    if (r.kind == kind && r.report_id == id) return (r.bits + 7) / 8 + (numbered ? 1 : 0);
  }
  return 0;
}

bool Descriptor::within(int index, int ancestor) const {
  for (int c = index; c >= 0; c = collections[static_cast<std::size_t>(c)].parent) {
    if (c == ancestor) return true;
  }
  return false;
}

Descriptor parse_descriptor(std::span<const std::uint8_t> bytes) { return Parser(bytes).run(); }

}  // namespace chaserig::acquisition::hid
