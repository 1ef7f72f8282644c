// Fitting and the positions' frame: sessions written by hand (motion.tsv and channels.tsv with or
// without a reference_frame column, as other tools write them), fit's default output, and the
// capture-frame refusal of `fit` and `model fit`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/position_frame.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "experiments/session_fit.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
namespace acq = acquisition;
using testing_support::run_command;

using testing_support::kExe;

// A 6 s session at 240 Hz: a target every 1.2 s, each reached 0.2 s after it appears by one
// minimum-jerk reach of 0.5 s. `frame` is the reference_frame column's value, none: no column.
acq::SessionPaths write_session(const fs::path& dataset, const std::string& subject,
                                const std::optional<std::string>& frame) {
  const acq::SessionPaths p{dataset, subject, "1", "hand", std::nullopt};
  fs::create_directories(p.motion_tsv().parent_path());
  const std::string extra_head = frame ? "\treference_frame" : "";
  const std::string pos = frame ? "\t" + *frame : "";
  const std::string none = frame ? "\tn/a" : "";
  std::ofstream(p.channels_tsv()) << "name\tcomponent\ttype\ttracked_point\tunits" << extra_head
                                  << "\nlatency\tn/a\tLATENCY\tn/a\ts" << none
                                  << "\nfinger_x\tx\tPOS\tfinger\tm" << pos
                                  << "\nfinger_y\ty\tPOS\tfinger\tm" << pos
                                  << "\nfinger_z\tz\tPOS\tfinger\tm" << pos << "\n";
  const double targets[5][2] = {{0.3, 0.2}, {0.6, 0.3}, {0.2, 0.35}, {0.5, 0.1}, {0.7, 0.4}};
  std::ofstream events(p.events_tsv());
  events << "onset\tduration\ttrial_type\ttarget_x\ttarget_y\n";
  for (int k = 0; k < 5; ++k) {
    events << 1.2 * k << "\t1.2\ttarget\t" << targets[k][0] << "\t" << targets[k][1] << "\n";
  }
  std::ofstream motion(p.motion_tsv());
  motion.precision(9);
  for (int i = 0; i < 6 * 240; ++i) {
    const double t = i / 240.0;
    double x = 0.44, y = 0.25;  // at rest at the display's centre until the first reach
    for (int k = 0; k < 5; ++k) {
      const double s = std::clamp((t - 1.2 * k - 0.2) / 0.5, 0.0, 1.0);
      const double shape = s * s * s * (10 - 15 * s + 6 * s * s);
      const double from_x = k == 0 ? 0.44 : targets[k - 1][0];
      const double from_y = k == 0 ? 0.25 : targets[k - 1][1];
      x += (targets[k][0] - from_x) * shape;
      y += (targets[k][1] - from_y) * shape;
    }
    motion << t << "\t" << x << "\t" << y << "\t0.05\n";
  }
  return p;
}

// The reader fills MotionRecording::position_frame from channels.tsv once it reads the
// reference_frame column; until then the end-to-end capture-frame tests have nothing to see.
TEST(PositionFrame, NamesRoundTrip) {
  for (const auto f :
       {acq::PositionFrame::Screen, acq::PositionFrame::Capture, acq::PositionFrame::Unknown}) {
    EXPECT_EQ(acq::position_frame_from_string(acq::to_string(f)), f);
  }
  EXPECT_EQ(acq::to_string(acq::PositionFrame::Capture), std::string("capture"));
  EXPECT_FALSE(acq::position_frame_from_string("Screen").has_value());
  EXPECT_FALSE(acq::position_frame_from_string("").has_value());
}

TEST(FitFrame, EachStatedFrameGetsItsWarningOrRefusal) {
  acq::MotionRecording rec;
  const fs::path motion = "ds/sub-1/ses-1/motion/sub-1_ses-1_task-chase_tracksys-x_motion.tsv";
  rec.position_frame = acq::PositionFrame::Screen;
  EXPECT_TRUE(experiments::position_frame_warnings(rec, motion, false).empty());
  rec.position_frame = std::nullopt;
  auto w = experiments::position_frame_warnings(rec, motion, false);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("read as the screen frame"), std::string::npos) << w[0];
  rec.position_frame = acq::PositionFrame::Unknown;
  w = experiments::position_frame_warnings(rec, motion, false);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("frame is unknown"), std::string::npos) << w[0];
  rec.position_frame = acq::PositionFrame::Capture;
  try {
    experiments::position_frame_warnings(rec, motion, false);
    ADD_FAILURE() << "capture-frame positions were fitted without --allow-capture-frame";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(motion.string(), 0), 0u) << m;
    EXPECT_NE(m.find("chaserig run --calibration"), std::string::npos) << m;
    EXPECT_NE(m.find("--allow-capture-frame"), std::string::npos) << m;
  }
  w = experiments::position_frame_warnings(rec, motion, true);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("CAPTURE FRAME"), std::string::npos) << w[0];
}

TEST(FitFrame, ASessionThatDoesNotSayIsScreenFrameWithANoteAndFitsIntoItsDerivatives) {
  testing_support::TempDir dir("fit_frame_none");
  const auto p = write_session(dir.path(), "1", std::nullopt);
  const auto r = run_command(kExe + " fit " + p.motion_tsv().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path expected = dir.path() / "derivatives" / "chaserig-fit" / "sub-1" / "ses-1" /
                            "sub-1_ses-1_task-chase_tracksys-hand_fit.json";
  ASSERT_TRUE(fs::exists(expected)) << r.output;
  EXPECT_NE(r.output.find("fit       " + expected.string()), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir.path() / "derivatives" / "chaserig-fit" / "dataset_description.json"));
  const auto fit = chaserig::read_json_file(expected);
  EXPECT_EQ(fit["position_frame"], "screen");
  ASSERT_FALSE(fit["warnings"].empty());
  EXPECT_NE(fit["warnings"][0].get<std::string>().find("does not state"), std::string::npos);
  EXPECT_GE(fit["submovements"].size(), 4u) << fit.dump();
}

TEST(FitFrame, DatasetWarningsNameTheirSession) {
  testing_support::TempDir dir("fit_frame_dataset");
  write_session(dir.path(), "1", std::nullopt);
  write_session(dir.path(), "2", std::nullopt);
  const auto r = run_command(kExe + " fit " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("chaserig: warning: sub-1/ses-1: channels.tsv does not state"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("chaserig: warning: sub-2/ses-1: "), std::string::npos) << r.output;
}

TEST(FitFrame, CaptureFrameIsRefusedUnlessAllowedAndThenWarnedLoudly) {
  testing_support::TempDir dir("fit_frame_capture");
  const auto p = write_session(dir.path(), "1", "capture");
  const std::string out = (dir.path() / "fit.json").string();
  auto r = run_command(kExe + " fit " + p.motion_tsv().string() + " --out " + out);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(p.motion_tsv().string() + ": positions are in the device's capture"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run_command(kExe + " fit " + p.motion_tsv().string() + " --allow-capture-frame --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: POSITIONS ARE IN THE DEVICE'S CAPTURE FRAME"),
            std::string::npos)
      << r.output;
  const auto fit = chaserig::read_json_file(out);
  EXPECT_EQ(fit["position_frame"], "capture");
  EXPECT_NE(fit["warnings"][0].get<std::string>().find("CAPTURE FRAME"), std::string::npos);
}

TEST(FitFrame, UnknownFrameIsFittedWithAWarning) {
  testing_support::TempDir dir("fit_frame_unknown");
  const auto p = write_session(dir.path(), "1", "unknown");
  const std::string out = (dir.path() / "fit.json").string();
  const auto r = run_command(kExe + " fit " + p.motion_tsv().string() + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto fit = chaserig::read_json_file(out);
  EXPECT_EQ(fit["position_frame"], "unknown");
  EXPECT_NE(fit["warnings"][0].get<std::string>().find("frame is unknown"), std::string::npos);
}

TEST(FitFrame, ModelFitRefusesAFitOfCaptureFramePositionsUnlessAllowed) {
  testing_support::TempDir dir("model_frame");
  const auto p = write_session(dir.path(), "1", std::nullopt);
  const std::string fit_path = (dir.path() / "fit.json").string();
  ASSERT_EQ(run_command(kExe + " fit " + p.motion_tsv().string() + " --out " + fit_path).exit_code,
            0);
  auto fit = chaserig::read_json_file(fit_path);
  fit["position_frame"] = "capture";
  chaserig::write_json_atomically(fit_path, fit);
  const std::string model = (dir.path() / "model.json").string();
  auto r = run_command(kExe + " model fit " + fit_path + " --out " + model);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(fit_path + ": fitted from positions in a device's capture frame"),
            std::string::npos)
      << r.output;
  r = run_command(kExe + " model fit " + fit_path + " --allow-capture-frame --out " + model);
  EXPECT_EQ(r.output.find("positions in a device's capture frame, whose"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace chaserig
