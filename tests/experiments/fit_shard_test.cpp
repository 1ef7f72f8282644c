// `chaserig fit DATASET --shard K/N`: the parser, slices that are disjoint and cover the dataset,
// shards run at once giving byte for byte one whole run's derivatives (BIDS-valid), bad values,
// an empty shard.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "experiments/dataset_shard.hpp"
#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using experiments::parse_dataset_shard;
using experiments::sessions_of_shard;
using testing::HasSubstr;
using testing_support::run_command;

using testing_support::kExe;

TEST(FitShard, ParsesKOfNAndNothingElse) {
  const auto s = parse_dataset_shard("3/10");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->k, 3u);
  EXPECT_EQ(s->n, 10u);
  EXPECT_TRUE(parse_dataset_shard("1/1"));
  EXPECT_TRUE(parse_dataset_shard("10/10"));
  for (const char* bad : {"", "3", "/3", "3/", "0/3", "4/3", "1/0", "-1/3", "+1/3", " 1/3", "1/3 ",
                          "1/3/4", "a/b", "1.5/3", "1/99999999999999999999999"}) {
    EXPECT_FALSE(parse_dataset_shard(bad)) << bad;
  }
}

TEST(FitShard, SlicesAreDisjointAndCoverEverySession) {
  for (int m = 0; m <= 7; ++m) {
    std::vector<int> all(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) all[static_cast<std::size_t>(i)] = i;
    for (std::size_t n = 1; n <= 5; ++n) {
      std::vector<int> seen;
      for (std::size_t k = 1; k <= n; ++k) {
        const auto mine = sessions_of_shard(all, {k, n});
        seen.insert(seen.end(), mine.begin(), mine.end());
      }
      std::sort(seen.begin(), seen.end());
      EXPECT_EQ(seen, all) << m << " sessions in " << n << " shards";
    }
  }
}

// Every file under `root`, by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files[fs::relative(e.path(), root).string()] = bytes.str();
  }
  return files;
}

TEST(FitShard, ShardsRunAtOnceEqualOneWholeRunByteForByte) {
  testing_support::TempDir dir("fit_shard");
  const std::string d = dir.path().string();
  int seed = 1;
  for (const char* subject : {"1", "2"}) {
    for (const char* session : {"a", "b", "c"}) {
      if (std::string(subject) == "2" && std::string(session) == "c") continue;
      const auto r =
          run_command(kExe + " run --device sim: --duration 8 --seed " + std::to_string(seed++) +
                      " --out " + d + " --subject " + subject + " --session " + session);
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
  }
  auto r = run_command(kExe + " fit " + d);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path fits = dir.path() / "derivatives" / "chaserig-fit";
  const auto whole = tree(fits);
  ASSERT_EQ(whole.size(), 6u);  // five FIT_JSONs and the derivative's description
  fs::remove_all(fits);

  // Three shards at once, as an array job runs them, into the same derivatives folder.
  r = run_command("for k in 1 2 3; do " + kExe + " fit " + d + " --shard $k/3 > " + d +
                  "/shard$k.log 2>&1 & done; wait");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::size_t fitted = 0;
  for (int k = 1; k <= 3; ++k) {
    const auto log = read_text_file(dir.path() / ("shard" + std::to_string(k) + ".log"));
    EXPECT_THAT(log, HasSubstr("of the dataset's 5 sessions")) << log;
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);) fitted += line.starts_with("fit ") ? 1 : 0;
  }
  EXPECT_EQ(fitted, 5u);
  EXPECT_EQ(tree(fits), whole);

  const auto description = read_json_file(fits / "dataset_description.json");
  EXPECT_EQ(description["DatasetType"], "derivative");
  EXPECT_EQ(description["GeneratedBy"][0]["Name"], "chaserig");
  EXPECT_TRUE(description["GeneratedBy"][0].contains("Version"));
  for (const auto& name : {"shard1.log", "shard2.log", "shard3.log"}) fs::remove(dir.path() / name);
  EXPECT_EQ(testing_support::bids_validator_errors(dir.path()), nlohmann::json::array());
}

TEST(FitShard, BadShardIsAUsageErrorNamingTheOption) {
  testing_support::TempDir dir("fit_shard_bad");
  const std::string d = dir.path().string();
  ASSERT_EQ(run_command(kExe + " run --device sim: --duration 3 --seed 1 --out " + d +
                        " --subject 1 --session a")
                .exit_code,
            0);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0"}) {
    const auto r = run_command(kExe + " fit " + d + " --shard " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("--shard")) << r.output;
    EXPECT_THAT(r.output, HasSubstr("1 <= K <= N")) << r.output;
  }
  const auto r = run_command(kExe + " fit " + d +
                             "/sub-1/ses-a/motion/sub-1_ses-a_task-chase_tracksys-sim_motion.tsv "
                             "--shard 1/2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("give a dataset folder")) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "derivatives" / "chaserig-fit"));

  // More shards than sessions (an array job sized for a bigger study): the empty one is no error.
  const auto empty = run_command(kExe + " fit " + d + " --shard 2/2");
  EXPECT_EQ(empty.exit_code, 0) << empty.output;
  EXPECT_THAT(empty.output, HasSubstr("2/2: 0 of the dataset's 1 sessions"));
  EXPECT_FALSE(fs::exists(dir.path() / "derivatives" / "chaserig-fit" / "sub-1"));
}

}  // namespace
}  // namespace chaserig
