// `chaserig fit` and `chaserig model fit` as a user runs them: the FIT_JSON fields, a dataset
// fitted into derivatives, a model from the fits, the real li-square recordings, and bad input.
#include <gtest/gtest.h>

#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using testing_support::run_command;

using testing_support::kExe;

TEST(FitCommands, SessionToFitJsonToModel) {
  testing_support::TempDir dir("fit_cmd");
  const std::string d = dir.path().string();
  ASSERT_EQ(run_command(kExe + " run --device sim: --duration 120 --seed 5 --out " + d +
                        " --subject 1 --session a")
                .exit_code,
            0);
  const std::string motion =
      d + "/sub-1/ses-a/motion/sub-1_ses-a_task-chase_tracksys-sim_motion.tsv";
  auto r = run_command(kExe + " fit " + motion + " --out " + d + "/fit.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto fit = read_json_file(d + "/fit.json");
  for (const char* key :
       {"method", "threshold", "e_normalized", "submovements", "targets", "stimuli"}) {
    EXPECT_TRUE(fit.contains(key)) << key;
  }
  EXPECT_EQ(fit["method"], "vector");
  EXPECT_EQ(fit["overlap_moves"], true);
  EXPECT_NEAR(fit["velocity_fit_rate_hz"].get<double>(), 80.0, 1.0);  // every third sample of 240
  EXPECT_LE(fit["e_normalized"].get<double>(), fit["threshold"].get<double>());
  ASSERT_GT(fit["submovements"].size(), 100u);
  const auto& m = fit["submovements"][0];
  for (const char* key :
       {"onset", "end", "amplitude", "peak_speed", "start", "displacement", "stimulus"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_EQ(m["start"].size(), 3u);
  EXPECT_EQ(fit["targets"].size(), fit["submovements"].size());
  // The recording read back (times to the microsecond) shows the simulated tracker's noise, and
  // the fit finds the simulated reaches, not noise: 331 pulses for 286 reaches when the grid's
  // rate was the median step's 239.98 Hz and the noise seemed 0.3 mm.
  EXPECT_NEAR(fit["position_noise_m"].get<double>(), 0.5e-3, 0.025e-3);
  const auto truth = read_json_file(d +
                                    "/derivatives/chaserig-sim/sub-1/ses-a/"
                                    "sub-1_ses-a_task-chase_truth.json");
  const auto reaches = static_cast<double>(truth["reaches"].size());
  EXPECT_NEAR(static_cast<double>(fit["submovements"].size()), reaches, 0.03 * reaches);
  const auto& s = fit["stimuli"][0];
  for (const char* key : {"index", "onset", "position", "reaction_time", "reached"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }

  r = run_command(kExe + " model fit " + d + "/fit.json --out " + d + "/model.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto model = read_json_file(d + "/model.json");
  EXPECT_NEAR(model["t_reaction"].get<double>(), 0.155, 0.01);
  EXPECT_TRUE(model["reach"].contains("r2"));
  EXPECT_GT(model["n_submovements"].get<int>(), 100);
  // A fitted subject can be simulated.
  r = run_command(kExe + " run --seed 1 --device 'sim:?model=" + d +
                  "/model.json' --duration 5 --out " + d + " --subject 1 --session b");
  EXPECT_EQ(r.exit_code, 0) << r.output;

  r = run_command(kExe + " fit " + motion + " --method paper --out " + d + "/paper.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_json_file(d + "/paper.json")["method"], "paper");

  r = run_command(kExe + " fit " + motion + " --no-overlap-moves --out " + d + "/plain.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto plain = read_json_file(d + "/plain.json");
  EXPECT_EQ(plain["overlap_moves"], false);
  EXPECT_LE(plain["e_normalized"].get<double>(), plain["threshold"].get<double>());

  r = run_command(kExe + " fit " + d);  // the whole dataset, into derivatives
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.path() / "derivatives/chaserig-fit/sub-1/ses-a/"
                                      "sub-1_ses-a_task-chase_tracksys-sim_fit.json"));
  EXPECT_TRUE(fs::exists(dir.path() / "derivatives/chaserig-fit/sub-1/ses-b/"
                                      "sub-1_ses-b_task-chase_tracksys-sim_fit.json"));
}

TEST(FitCommands, RealTrackerRecordingsImportAndFitUnderTheThreshold) {
  testing_support::TempDir dir("fit_real");
  const std::string d = dir.path().string();
  const fs::path li = fs::path(CHASERIG_SHARED_DATA) / "real" / "li-square";
  int n = 0;
  for (const char* file :
       {"li_square_left_10_16.csv", "li_square_right_1_21.csv", "li_square_right_2_2.csv"}) {
    const std::string ses = testing_support::numbered("s", ++n);
    ASSERT_EQ(run_command(kExe + " import csv " + (li / file).string() +
                          " --time-col 8 --pos-cols 2,3,4 --pos-unit cm --out " + d +
                          " --subject li --session " + ses)
                  .exit_code,
              0);
    const std::string motion = d + "/sub-li/ses-" + ses + "/motion/sub-li_ses-" + ses +
                               "_task-chase_tracksys-imported_motion.tsv";
    const auto r = run_command(kExe + " fit " + motion + " --out " + d + "/" + ses + ".json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto fit = read_json_file(d + "/" + ses + ".json");
    EXPECT_LE(fit["e_normalized"].get<double>(), fit["threshold"].get<double>()) << file;
    EXPECT_GE(fit["submovements"].size(), 2u) << file;
    for (const auto& m : fit["submovements"]) {
      const double duration = m["end"].get<double>() - m["onset"].get<double>();
      EXPECT_GE(duration, 0.1) << file;
      EXPECT_LE(duration, 1.5) << file;
    }
    EXPECT_TRUE(fit["stimuli"].empty());
  }
}

TEST(FitCommands, BadInputIsAClearError) {
  testing_support::TempDir dir("fit_bad");
  const std::string d = dir.path().string();
  auto r = run_command(kExe + " fit " + d + "/none_motion.tsv --out x.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  ASSERT_EQ(
      run_command(kExe + " run --device sim: --duration 3 --out " + d + " --subject 1 --session a")
          .exit_code,
      0);
  const std::string motion =
      d + "/sub-1/ses-a/motion/sub-1_ses-a_task-chase_tracksys-sim_motion.tsv";
  // Without --out one session goes where `fit DATASET` would put it.
  r = run_command(kExe + " fit " + motion);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fit       " + d +
                          "/derivatives/chaserig-fit/sub-1/ses-a/"
                          "sub-1_ses-a_task-chase_tracksys-sim_fit.json"),
            std::string::npos)
      << r.output;
  r = run_command(kExe + " fit " + motion + " --method magic --out x.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  write_file_atomically(d + "/broken.json", "{\"submovements\": 3}");
  r = run_command(kExe + " model fit " + d + "/broken.json --out " + d + "/m.json");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("broken.json"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace chaserig
