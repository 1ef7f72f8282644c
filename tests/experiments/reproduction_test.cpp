// `chaserig generate` and `chaserig compare`: a reproduction from a session's own fitted model is
// alike by every KS statistic, a clearly different subject is not, the generated session is
// validator-clean and names its model, and bad input is refused naming file and field.
#include <gtest/gtest.h>

#include <fstream>

#include "experiments/session_compare.hpp"
#include "experiments/session_fit.hpp"
#include "experiments/session_generate.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/core/ks_test.hpp"
#include "fitting/model_fit.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using experiments::GenerateRequest;
using testing_support::run_command;

using testing_support::kExe;

// The paper's subject, every field given; and one that reacts twice as late, reaches slower per
// metre but faster at short distance, with a quarter of the duration jitter and a fraction of
// the goal jitter.
const char* kPaperModel =
    R"({"t_reaction": 0.155, "reach": {"a": 0.4008, "b": 0.3637}, "eps_reach": 0.13,
        "eps_target": {"h": 0.5, "c": 0.05, "d": 0.05}})";
const char* kOtherModel =
    R"({"t_reaction": 0.30, "reach": {"a": 0.8, "b": 0.25}, "eps_reach": 0.05,
        "eps_target": {"h": 0.2, "c": 0.02, "d": 0.1}})";

// The KS test's level: with about 140 reached targets and 300 submovements a session, D at
// alpha = 0.001 is 1.95 sqrt(2/140) = 0.23 for per-target features and 0.16 per submovement.
// Over seeds 1-10 of tests/benchmarks/reproduction_similarity.sh (120 s sessions) the
// reproduction stays below it on every feature and the other subject above it on these three.
constexpr double kAlpha = 0.001;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

fs::path motion_of(const fs::path& dataset, const std::string& subject) {
  return dataset / ("sub-" + subject) / "ses-01" / "motion" /
         ("sub-" + subject + "_ses-01_task-chase_tracksys-sim_motion.tsv");
}

double bound(const KsResult& ks) { return ks_critical_value(kAlpha, ks.n_a, ks.n_b); }

TEST(Reproduction, ReproducedSessionMatchesItsRecordingAndADifferentSubjectDoesNot) {
  testing_support::TempDir dir("reproduction");
  const fs::path ds = dir.path() / "ds";
  write_text(dir.path() / "paper.json", kPaperModel);
  write_text(dir.path() / "other.json", kOtherModel);

  GenerateRequest rec;
  rec.model_json = dir.path() / "paper.json";
  rec.seed = 31;  // held out: the models and level were chosen on seeds 1-10
  rec.duration_s = 120.0;
  rec.dataset = ds;
  rec.subject = "rec";
  experiments::generate_session(rec);

  // Its own model, fitted from it.
  experiments::FitRequest fit;
  fit.motion_tsv = motion_of(ds, "rec");
  const fs::path fit_file =
      experiments::write_fit_derivative(fit.motion_tsv, experiments::fit_session(fit));
  const fs::path model_file = dir.path() / "rec_model.json";
  write_json_atomically(model_file,
                        fitting::model_fit_to_json(experiments::fit_model_files({fit_file})));

  GenerateRequest repro;
  repro.model_json = model_file;
  repro.events_tsv = ds / "sub-rec" / "ses-01" / "motion" / "sub-rec_ses-01_task-chase_events.tsv";
  repro.seed = 1031;
  repro.dataset = ds;
  repro.subject = "repro";
  experiments::generate_session(repro);

  GenerateRequest other = rec;
  other.model_json = dir.path() / "other.json";
  other.seed = 2031;
  other.subject = "other";
  experiments::generate_session(other);

  const auto same = experiments::compare_sessions(ds / "sub-rec", ds / "sub-repro");
  ASSERT_EQ(same.features.size(), 6u);
  for (const auto& f : same.features) {
    EXPECT_LT(f.ks.statistic, bound(f.ks)) << f.name << " p " << f.ks.p_value;
    EXPECT_GT(f.ks.n_a, 100) << f.name;
    EXPECT_GT(f.ks.n_b, 100) << f.name;
  }
  // One schedule: the paths are compared; two chasing hands differ by centimetres, not metres.
  ASSERT_TRUE(same.path.has_value()) << same.path_note;
  EXPECT_GT(same.path->mean_mm, 5.0);
  EXPECT_LT(same.path->mean_mm, 150.0);
  EXPECT_GE(same.path->p95_mm, same.path->mean_mm);

  const auto differ = experiments::compare_sessions(ds / "sub-rec", ds / "sub-other");
  for (const auto& f : differ.features) {
    if (f.name == "duration" || f.name == "reaction_time" || f.name == "endpoint_error") {
      EXPECT_GT(f.ks.statistic, bound(f.ks)) << f.name;
      EXPECT_LT(f.ks.p_value, kAlpha) << f.name;
    }
  }
  EXPECT_FALSE(differ.path.has_value());  // another seed, another schedule

  // The command prints the table and writes the JSON the issue names.
  const fs::path out = dir.path() / "cmp.json";
  const auto r = run_command(kExe + " compare " + (ds / "sub-rec").string() + " " +
                             motion_of(ds, "other").string() + " --json " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("reaction_time"), std::string::npos) << r.output;
  const auto j = read_json_file(out);
  for (const char* name :
       {"duration", "peak_speed", "amplitude", "reaction_time", "endpoint_error", "corrections"}) {
    ASSERT_TRUE(j["features"].contains(name)) << name;
    for (const char* key : {"ks", "p", "n_a", "n_b"}) {
      EXPECT_TRUE(j["features"][name].contains(key)) << name << "." << key;
    }
  }
  EXPECT_TRUE(j["path"].is_null());
  EXPECT_DOUBLE_EQ(j["features"]["duration"]["ks"].get<double>(), differ.features[0].ks.statistic);

  // Generated sessions are recordings like any other: validator-clean, naming their model.
  EXPECT_EQ(testing_support::bids_validator_errors(ds), nlohmann::json::array());
  const auto events_json = read_json_file(ds / "sub-repro" / "ses-01" / "motion" /
                                          "sub-repro_ses-01_task-chase_events.json");
  const auto& generated = events_json["ChaseRig"]["Generated"];
  EXPECT_EQ(generated["Model"], fs::absolute(model_file).lexically_normal().string());
  EXPECT_EQ(generated["Schedule"], fs::absolute(*repro.events_tsv).lexically_normal().string());
  EXPECT_NEAR(generated["Parameters"]["t_reaction"].get<double>(),
              read_json_file(model_file)["t_reaction"].get<double>(), 1e-12);
}

TEST(Reproduction, GenerateFromTheCommandLineUnderARecordedSchedule) {
  testing_support::TempDir dir("generate_cli");
  const std::string d = dir.path().string();
  write_text(dir.path() / "paper.json", kPaperModel);
  auto r =
      run_command(kExe + " generate --model " + d + "/paper.json --seed 4 --duration 10 --out " +
                  d + "/ds --subject a --session 01 --rate 120 --noise-mm 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string events = d + "/ds/sub-a/ses-01/motion/sub-a_ses-01_task-chase_events.tsv";
  r = run_command(kExe + " generate --model " + d + "/paper.json --events " + events + " --out " +
                  d + "/ds --subject b --session 01");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The same targets at the same times: the path distance is defined.
  r = run_command(kExe + " compare " + d + "/ds/sub-a " + d + "/ds/sub-b");
  EXPECT_NE(r.output.find("path      mean"), std::string::npos) << r.output;
  const auto motion_json = read_json_file(
      d + "/ds/sub-a/ses-01/motion/sub-a_ses-01_task-chase_tracksys-sim_motion.json");
  EXPECT_EQ(motion_json["SamplingFrequency"].get<double>(), 120.0);
  // Neither a schedule nor a seed and duration: a usage error.
  r = run_command(kExe + " generate --model " + d + "/paper.json --seed 1 --out " + d +
                  "/ds --subject c --session 01");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--duration"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d + "/ds/sub-c"));
}

struct BadModel {
  const char* json;
  const char* names;  // what the message must name beside the file
};

TEST(Reproduction, GenerateRefusesAnIncompleteOrOutOfRangeModelAndWritesNothing) {
  testing_support::TempDir dir("generate_bad_model");
  const BadModel cases[] = {
      {R"({"reach": {"a": 0.4, "b": 0.36}, "eps_reach": 0.1, "eps_target": {"h": 0.5, "c": 0.05, "d": 0.05}})",
       "t_reaction: missing"},
      {R"({"t_reaction": 0.15, "reach": {"a": 0.4}, "eps_reach": 0.1, "eps_target": {"h": 0.5, "c": 0.05, "d": 0.05}})",
       "reach.b: missing"},
      {R"({"t_reaction": 0.15, "reach": {"a": 0.4, "b": 0.36}, "eps_reach": -0.1, "eps_target": {"h": 0.5, "c": 0.05, "d": 0.05}})",
       "eps_reach: must be >= 0"},
      {R"({"t_reaction": 7, "reach": {"a": 0.4, "b": 0.36}, "eps_reach": 0.1, "eps_target": {"h": 0.5, "c": 0.05, "d": 0.05}})",
       "t_reaction: must be in [0, 2]"},
      {R"({"t_reaction": 0.15, "reach": {"a": 0.4, "b": 0.36}, "eps_reach": 0.1, "eps_target": {"h": "x", "c": 0.05, "d": 0.05}})",
       "eps_target.h: expected a number"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const fs::path model = dir.path() / testing_support::numbered("model", i++);
    write_text(model, c.json);
    const fs::path out = dir.path() / "ds";
    const auto r =
        run_command(kExe + " generate --model " + model.string() + " --seed 1 --duration 5 --out " +
                    out.string() + " --subject 1 --session 01");
    EXPECT_NE(r.exit_code, 0) << c.json;
    EXPECT_NE(r.output.find(model.string() + ": " + c.names), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.json;
  }
}

TEST(Reproduction, CompareRefusesASessionWithoutEventsOrTooShortToFit) {
  testing_support::TempDir dir("compare_bad");
  const std::string d = dir.path().string();
  write_text(dir.path() / "paper.json", kPaperModel);
  ASSERT_EQ(
      run_command(kExe + " generate --model " + d + "/paper.json --seed 2 --duration 20 --out " +
                  d + "/ds --subject a --session 01")
          .exit_code,
      0);
  // Too short: a quarter second has no reach in it.
  ASSERT_EQ(
      run_command(kExe + " generate --model " + d + "/paper.json --seed 3 --duration 0.25 --out " +
                  d + "/ds --subject short --session 01")
          .exit_code,
      0);
  auto r = run_command(kExe + " compare " + d + "/ds/sub-a " + d + "/ds/sub-short --json " + d +
                       "/out.json");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("sub-short"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("too short"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d + "/out.json"));

  // Without its events file.
  const fs::path events = fs::path(d) / "ds/sub-a/ses-01/motion/sub-a_ses-01_task-chase_events.tsv";
  fs::rename(events, fs::path(d) / "moved_events.tsv");
  r = run_command(kExe + " compare " + d + "/ds/sub-a " + d + "/ds/sub-a --json " + d +
                  "/out.json");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(events.string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d + "/out.json"));

  // An events file with no targets cannot be reproduced.
  write_text(fs::path(d) / "empty_events.tsv",
             "onset\tduration\ttrial_type\ttarget_x\ttarget_y\ttarget_px_x\ttarget_px_y\tframe\n");
  r = run_command(kExe + " generate --model " + d + "/paper.json --events " + d +
                  "/empty_events.tsv --out " + d + "/ds2 --subject b --session 01");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("empty_events.tsv"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d + "/ds2"));
}

}  // namespace
}  // namespace chaserig
