// Parsing `--shard K/N` strictly: digits only, no signs or spaces, 1 <= K <= N.
#include "experiments/dataset_shard.hpp"

#include <charconv>

namespace chaserig::experiments {

namespace {

std::optional<std::size_t> positive(const std::string& digits) {
  std::size_t value = 0;
  const auto* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (digits.empty() || ec != std::errc{} || ptr != end || value == 0) return std::nullopt;
  return value;
}

}  // namespace

std::optional<DatasetShard> parse_dataset_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const auto k = positive(text.substr(0, slash));
  const auto n = positive(text.substr(slash + 1));
  if (!k || !n || *k > *n) return std::nullopt;
  return DatasetShard{*k, *n};
}

}  // namespace chaserig::experiments
