// Correction threshold: one sweep over the sorted misses counting misclassified reaches, so a few
// corrections the decomposition missed shift the threshold little.
#include "fitting/correction_threshold_fit.hpp"

#include <algorithm>

namespace chaserig::fitting {

std::optional<double> fit_correction_threshold(std::vector<MissOutcome> outcomes) {
  std::sort(outcomes.begin(), outcomes.end(),
            [](const MissOutcome& a, const MissOutcome& b) { return a.miss_m < b.miss_m; });
  const std::size_t n = outcomes.size();
  std::size_t uncorrected = 0;
  for (const auto& o : outcomes) uncorrected += o.corrected ? 0 : 1;
  if (uncorrected == 0 || uncorrected == n) return std::nullopt;
  // With the threshold just below outcomes[i], errors = corrected ones before i + uncorrected
  // ones from i on. Start at i = 0 and move the threshold up past one reach at a time.
  std::size_t errors = uncorrected, best_errors = uncorrected, best_i = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    errors += outcomes[i - 1].corrected ? 1 : 0;
    errors -= outcomes[i - 1].corrected ? 0 : 1;
    if (errors < best_errors && (i == n || outcomes[i].miss_m > outcomes[i - 1].miss_m)) {
      best_errors = errors;
      best_i = i;
    }
  }
  if (best_i == 0) return outcomes.front().miss_m * 0.5;
  if (best_i == n) return outcomes.back().miss_m;
  return 0.5 * (outcomes[best_i - 1].miss_m + outcomes[best_i].miss_m);
}

}  // namespace chaserig::fitting
