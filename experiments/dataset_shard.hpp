// `--shard K/N`: the K-th of N disjoint slices of a dataset's sessions, so a cluster's array job
// fits a study in N independent processes whose outputs together are one whole-dataset run.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace chaserig::experiments {

struct DatasetShard {
  std::size_t k = 1;  // 1-based, as Slurm's SLURM_ARRAY_TASK_ID usually counts
  std::size_t n = 1;
};

// "K/N" with 1 <= K <= N; nothing for anything else.
std::optional<DatasetShard> parse_dataset_shard(const std::string& text);

// The sessions of `shard` out of `sorted` (the dataset's stable order): every N-th from the K-th,
// so subjects whose sessions run long spread over the shards. Disjoint across K, their union all.
template <class T>
std::vector<T> sessions_of_shard(const std::vector<T>& sorted, const DatasetShard& shard) {
  std::vector<T> mine;
  for (std::size_t i = shard.k - 1; i < sorted.size(); i += shard.n) mine.push_back(sorted[i]);
  return mine;
}

}  // namespace chaserig::experiments
