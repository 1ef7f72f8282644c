// `chaserig report` as a user runs it: the demo session's report opened in headless Chromium with
// every figure drawn (one screenshot, figures at the page's fixed places), a dataset's report,
// and bad input (no events, too short, no gnuplot) leaving nothing behind.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "experiments/report_html.hpp"
#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using testing_support::run_command;

using testing_support::kExe;
const std::vector<std::string> kSessionFigures = {
    "speed",          "path",        "timing", "reaction_time", "duration_distance",
    "endpoint_error", "reproduction"};

// What is left in `dir` besides `keep`: a failed report must leave no folder, partial or not.
std::vector<std::string> leftovers(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) out.push_back(name);
  }
  return out;
}

std::string read_all(const fs::path& p) { return read_text_file(p); }

class Report : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing_support::TempDir("report");
    const auto r = run_command(kExe + " demo --seed 4 --duration 60 --out " +
                               (dir_->path() / "demo").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    session_ = dir_->path() / "demo" / "sub-demo" / "ses-01";
  }
  static void TearDownTestSuite() { delete dir_; }
  static testing_support::TempDir* dir_;
  static fs::path session_;
};
testing_support::TempDir* Report::dir_ = nullptr;
fs::path Report::session_;

// Fraction of pixels in the box that are not near-white, and of those that are coloured.
struct Ink {
  double dark = 0.0, coloured = 0.0;
  int columns_with_ink = 0;
};
Ink ink_in(const cv::Mat& shot, int x0, int y0, int w, int h) {
  Ink ink;
  int dark = 0, coloured = 0;
  std::vector<bool> column(static_cast<std::size_t>(w), false);
  for (int y = y0; y < std::min(y0 + h, shot.rows); ++y) {
    for (int x = x0; x < std::min(x0 + w, shot.cols); ++x) {
      const auto& p = shot.at<cv::Vec3b>(y, x);
      const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
      if (lo < 200) {
        ++dark;
        column[static_cast<std::size_t>(x - x0)] = true;
      }
      if (hi - lo > 60) ++coloured;
    }
  }
  ink.dark = static_cast<double>(dark) / (w * h);
  ink.coloured = static_cast<double>(coloured) / (w * h);
  ink.columns_with_ink = static_cast<int>(std::count(column.begin(), column.end(), true));
  return ink;
}

TEST_F(Report, DemoSessionReportHasEveryFigureDrawnInChromium) {
  const fs::path out = dir_->path() / "report";
  auto r = run_command(kExe + " report " + session_.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_all(out / "index.html");
  // Self-contained: every image is embedded, nothing is fetched.
  int embedded = 0;
  for (auto at = html.find("src=\""); at != std::string::npos; at = html.find("src=\"", at + 1)) {
    EXPECT_EQ(html.compare(at + 5, 26, "data:image/svg+xml;base64,"), 0) << html.substr(at, 80);
    ++embedded;
  }
  EXPECT_EQ(embedded, static_cast<int>(kSessionFigures.size()));
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  for (const auto& name : kSessionFigures) {
    EXPECT_NE(html.find("id=\"fig-" + name + "\""), std::string::npos) << name;
    const std::string svg = read_all(out / (name + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("<path"), std::string::npos) << name;  // something is drawn
    const std::string pdf = read_all(out / (name + ".pdf"));
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u) << name;
    EXPECT_GT(pdf.size(), 4000u) << name;
  }
  // Axes are labelled with units.
  for (const char* label :
       {"time (s)", "tangential speed (m/s)", "x, screen (mm)", "reaction time (ms)",
        "reach distance l (mm)", "reach duration (s)", "endpoint error per axis (mm)"}) {
    EXPECT_NE(read_all(out / "figures.gp").find(label), std::string::npos) << label;
  }
  // The fit chaserig demo wrote is the one reported.
  EXPECT_NE(html.find("derivatives/chaserig-fit"), std::string::npos);
  // Recorded against reproduced: the compare table, every feature a row, the model and session.
  for (const char* feature :
       {"<td>duration</td>", "<td>peak_speed</td>", "<td>amplitude</td>", "<td>reaction_time</td>",
        "<td>endpoint_error</td>", "<td>corrections</td>", "path distance (same targets)"}) {
    EXPECT_NE(html.find(feature), std::string::npos) << feature;
  }
  EXPECT_TRUE(fs::exists(out / "model.json"));
  EXPECT_TRUE(fs::exists(out / "reproduced" / "sub-demo" / "ses-01" / "motion" /
                         "sub-demo_ses-01_task-chase_tracksys-sim_motion.tsv"));

  // One Chromium launch, one screenshot of the whole page.
  using namespace experiments;
  const int n = static_cast<int>(kSessionFigures.size());
  const int width = kPagePaddingPx * 2 + kImageWidthPx + 100;
  const int height = kHeaderPx + n * kFigureBlockPx;
  const fs::path shot = dir_->path() / "shot.png";
  r = run_command(
      "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
      "--force-device-scale-factor=1 --screenshot=" +
      shot.string() + " --window-size=" + std::to_string(width) + "," + std::to_string(height) +
      " file://" + (out / "index.html").string());
  ASSERT_TRUE(fs::exists(shot)) << r.output;
  const cv::Mat image = cv::imread(shot.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, width);
  ASSERT_EQ(image.rows, height);
  for (int k = 0; k < n; ++k) {
    const int top = kHeaderPx + k * kFigureBlockPx + kCaptionTopPx;
    // The upper 300 px of each box: every figure is at least that tall at 840 px wide.
    const Ink ink = ink_in(image, kPagePaddingPx, top, kImageWidthPx, 300);
    const std::string& name = kSessionFigures[static_cast<std::size_t>(k)];
    EXPECT_GT(ink.dark, 0.01) << name << ": nothing drawn";
    EXPECT_GT(ink.coloured, 0.002) << name << ": no data drawn in colour";
    EXPECT_GT(ink.columns_with_ink, kImageWidthPx / 2) << name << ": not across the figure";
  }
  // And the check tells a drawn figure from none: the margin right of the figures is blank.
  const Ink margin = ink_in(image, kPagePaddingPx + kImageWidthPx + 20, kHeaderPx, 60, 2000);
  EXPECT_LT(margin.dark, 0.001);
}

TEST_F(Report, ReplacesAnEarlierReportButNoOtherFolder) {
  const fs::path out = dir_->path() / "again";
  const std::string motion =
      (session_ / "motion" / "sub-demo_ses-01_task-chase_tracksys-sim_motion.tsv").string();
  ASSERT_EQ(run_command(kExe + " report " + motion + " --out " + out.string()).exit_code, 0);
  std::ofstream(out / "stale.txt") << "from before";
  auto r =
      run_command(kExe + " report " + motion + " --out " + out.string() + " --from 20 --length 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_NE(read_all(out / "index.html").find("20.00-25.00 s"), std::string::npos);

  const fs::path other = dir_->path() / "notes";
  fs::create_directories(other);
  std::ofstream(other / "mine.txt") << "keep";
  r = run_command(kExe + " report " + motion + " --out " + other.string());
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("is not a report"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(other / "mine.txt"));
}

TEST(ReportBadInput, NoEventsTooShortOrNoGnuplotLeaveNothingBehind) {
  testing_support::TempDir dir("report_bad");
  const fs::path d = dir.path();
  ASSERT_EQ(run_command(kExe + " run --device sim: --duration 30 --seed 2 --out " +
                        (d / "ds").string() + " --subject 1 --session a")
                .exit_code,
            0);
  ASSERT_EQ(run_command(kExe + " run --device sim: --duration 0.5 --seed 2 --out " +
                        (d / "ds").string() + " --subject 1 --session short")
                .exit_code,
            0);
  const fs::path motion =
      d / "ds/sub-1/ses-a/motion/sub-1_ses-a_task-chase_tracksys-sim_motion.tsv";
  const std::vector<std::string> keep = {"ds"};

  // No gnuplot on PATH: the package is named.
  auto r = run_command("PATH=/nonexistent " + kExe + " report " + motion.string() + " --out " +
                       (d / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("gnuplot not found"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gnuplot-nox"), std::string::npos) << r.output;
  EXPECT_TRUE(leftovers(d, keep).empty());

  // Too short to fit: named.
  const fs::path short_motion =
      d / "ds/sub-1/ses-short/motion/sub-1_ses-short_task-chase_tracksys-sim_motion.tsv";
  r = run_command(kExe + " report " + short_motion.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(short_motion.string()), std::string::npos) << r.output;
  EXPECT_TRUE(leftovers(d, keep).empty());

  // Without events: the events file is named.
  fs::remove(d / "ds/sub-1/ses-a/motion/sub-1_ses-a_task-chase_events.tsv");
  r = run_command(kExe + " report " + (d / "ds/sub-1/ses-a").string() + " --out " +
                  (d / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("sub-1_ses-a_task-chase_events.tsv"), std::string::npos) << r.output;
  EXPECT_TRUE(leftovers(d, keep).empty());

  // A dataset of nothing reportable.
  r = run_command(kExe + " report " + (d / "ds").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("no subject could be fitted"), std::string::npos) << r.output;
  EXPECT_TRUE(leftovers(d, keep).empty());
}

TEST(ReportDataset, OneRowPerSubjectAndTheSpreadOfTheirParameters) {
  testing_support::TempDir dir("report_dataset");
  const fs::path d = dir.path();
  const std::string ds = (d / "ds").string();
  // Two subjects, one a slow reacher, so the spread has something to show.
  std::ofstream(d / "slow.json") << R"({"t_reaction": 0.25, "reach": {"a": 0.6, "b": 0.45}})";
  ASSERT_EQ(run_command(kExe + " run --device sim: --duration 45 --seed 1 --out " + ds +
                        " --subject 1 --session a")
                .exit_code,
            0);
  ASSERT_EQ(run_command(kExe + " run --device 'sim:?model=" + (d / "slow.json").string() +
                        "' --duration 45 --seed 2 --out " + ds + " --subject 2 --session a")
                .exit_code,
            0);
  const auto r = run_command("(" + kExe + " report " + ds + " --out " + (d / "out").string() +
                             " 2>" + (d / "progress.txt").string() + ")");
  ASSERT_EQ(r.exit_code, 0) << r.output << read_all(d / "progress.txt");
  EXPECT_NE(read_all(d / "progress.txt").find("report: 2/2 sessions (100%)"), std::string::npos);
  const std::string html = read_all(d / "out" / "index.html");
  EXPECT_NE(html.find("id=\"fig-parameter_spread\""), std::string::npos);
  EXPECT_NE(html.find("<td>sub-1</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>sub-2</td>"), std::string::npos);
  EXPECT_GT(fs::file_size(d / "out" / "parameter_spread.pdf"), 4000u);
  // The slow subject's reaction time is the one that is 250 ms.
  const std::string rows = html.substr(html.find("<td>sub-1</td>"), 2000);
  const std::regex row(
      "<td>sub-2</td><td>1</td><td>[0-9]+</td><td>[0-9]+ / [0-9]+</td><td>(2[45][0-9])\\.");
  EXPECT_TRUE(std::regex_search(rows, row)) << rows;
}

}  // namespace
}  // namespace chaserig
