// The simulator's ground truth streamed to parts files: the assembled file holds exactly what the
// subject planned and saw, in the one-item-per-line layout, and a killed run's parts still make
// one.
#include "acquisition/sim/sim_truth.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "acquisition/dataset/file_io.hpp"
#include "fitting/core/random.hpp"

namespace chaserig::acquisition {
namespace {

namespace fs = std::filesystem;

class SimTruth : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("chaserig_truth_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  SessionPaths paths() const { return {root_, "01", "a", "sim", std::nullopt}; }
  fs::path root_;
};

const SimTruthInfo kInfo{7, 1000.0, 0.5, 20.0};
const Vec3 kHand{0.44, 0.25, 0.02};

// A seeded 10-minute session fed to the writer as the sim source feeds it; returns what the
// subject planned and the targets shown, as a caller keeping the whole history would see them.
struct Fed {
  std::vector<fitting::PlannedReach> reaches;
  std::vector<SimTruthTarget> targets;
};
Fed feed(SimTruthWriter& writer, double duration_s) {
  Fed fed;
  fitting::ChasingSubject subject(fitting::ModelParams{}, kInfo.seed, kHand);
  subject.on_reach_planned([&](const fitting::PlannedReach& r) {
    fed.reaches.push_back(r);
    writer.add_reach(r);
  });
  Rng rng(3);
  double next_onset_s = 0.0;
  for (int k = 0; k < static_cast<int>(duration_s * 100); ++k) {
    const double t = k / 100.0;
    while (next_onset_s <= t) {
      const SimTruthTarget g{static_cast<int>(fed.targets.size()),
                             next_onset_s,
                             {rng.uniform(0.05, 0.83), rng.uniform(0.05, 0.45), 0.02}};
      subject.show_target(g.index, g.onset_s, g.position_m);
      writer.add_target(g);
      fed.targets.push_back(g);
      next_onset_s += rng.uniform(0.1, 1.6);
    }
    subject.position_at(t);
  }
  return fed;
}

// The truth's text as it was written in one piece before it was streamed: the format readers
// (tests, benchmarks, end_to_end_recovery.sh) rely on.
std::string one_piece_text(const Fed& fed) {
  const nlohmann::json head = {{"model", fitting::model_to_json(fitting::ModelParams{})},
                               {"seed", kInfo.seed},
                               {"rate_hz", kInfo.rate_hz},
                               {"noise_mm", kInfo.noise_mm},
                               {"hover_mm", kInfo.hover_mm},
                               {"initial_hand", kHand},
                               {"time_base", "latency: seconds since session start"}};
  std::string text = "{\n";
  for (const auto& [key, value] : head.items())
    text += "  \"" + key + "\": " + value.dump() + ",\n";
  text += "  \"reaches\": [";
  for (std::size_t i = 0; i < fed.reaches.size(); ++i) {
    const auto& r = fed.reaches[i];
    const nlohmann::json item = {{"onset", r.onset_s},
                                 {"duration", r.duration_s},
                                 {"start", r.start},
                                 {"displacement", r.displacement},
                                 {"amplitude", norm(r.displacement)},
                                 {"target", r.target_index},
                                 {"corrective", r.corrective}};
    text += (i ? ",\n    " : "\n    ") + item.dump();
  }
  text += "\n  ],\n  \"targets\": [";
  for (std::size_t i = 0; i < fed.targets.size(); ++i) {
    const auto& t = fed.targets[i];
    const nlohmann::json item = {
        {"index", t.index}, {"onset", t.onset_s}, {"position", t.position_m}};
    text += (i ? ",\n    " : "\n    ") + item.dump();
  }
  return text + "\n  ]\n}\n";
}

TEST_F(SimTruth, StreamedTruthIsWhatTheSubjectPlannedInTheOnePieceLayout) {
  SimTruthWriter writer(paths(), fitting::ModelParams{}, kHand, kInfo);
  const Fed fed = feed(writer, 600.0);
  writer.finish();
  ASSERT_GT(fed.reaches.size(), 500u);
  const auto file = paths().sim_truth_json();
  EXPECT_EQ(read_text_file(file), one_piece_text(fed));

  const auto truth = read_json_file(file);
  ASSERT_EQ(truth["reaches"].size(), fed.reaches.size());
  for (std::size_t i = 0; i < fed.reaches.size(); ++i) {
    const auto& j = truth["reaches"][i];
    EXPECT_EQ(j["onset"].get<double>(), fed.reaches[i].onset_s) << i;  // exact: round-trip
    EXPECT_EQ((j["displacement"].get<std::array<double, 3>>()), fed.reaches[i].displacement) << i;
    EXPECT_EQ(j["target"].get<int>(), fed.reaches[i].target_index) << i;
  }
  ASSERT_EQ(truth["targets"].size(), fed.targets.size());
  EXPECT_EQ(truth["targets"].back()["onset"].get<double>(), fed.targets.back().onset_s);
  const auto parts = sim_truth_parts(paths());
  for (const auto& p : {parts.head, parts.reaches, parts.targets}) EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(fs::exists(root_ / "derivatives" / "chaserig-sim" / "dataset_description.json"));
}

TEST_F(SimTruth, AKilledRunsPartsMakeATruthWithoutTheTornLine) {
  Fed fed;
  {
    SimTruthWriter writer(paths(), fitting::ModelParams{}, kHand, kInfo);
    fed = feed(writer, 30.0);
  }  // never finished, as when the process is killed
  const auto parts = sim_truth_parts(paths());
  EXPECT_FALSE(fs::exists(paths().sim_truth_json()));
  std::ofstream(parts.reaches, std::ios::app) << R"({"onset": 31.2, "dura)";  // torn by the kill

  ASSERT_TRUE(finish_sim_truth(paths()));
  EXPECT_EQ(read_text_file(paths().sim_truth_json()), one_piece_text(fed));
  EXPECT_FALSE(fs::exists(parts.head));
  EXPECT_FALSE(fs::exists(parts.reaches));
  EXPECT_FALSE(finish_sim_truth(paths())) << "nothing left to assemble";
}

TEST_F(SimTruth, ARunWithoutItemsHasEmptyArrays) {
  SimTruthWriter writer(paths(), fitting::ModelParams{}, kHand, kInfo);
  writer.finish();
  const auto truth = read_json_file(paths().sim_truth_json());
  EXPECT_TRUE(truth["reaches"].empty());
  EXPECT_TRUE(truth["targets"].empty());
  EXPECT_EQ(truth["seed"], 7);
}

}  // namespace
}  // namespace chaserig::acquisition
