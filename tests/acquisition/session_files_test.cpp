// Motion-BIDS session files: written incrementally, read back by channel name, refused when they
// already exist, and malformed files reported with file and line.
#include <gtest/gtest.h>

#include <fstream>

#include "acquisition/dataset/file_io.hpp"
#include "acquisition/dataset/session_format.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "acquisition/dataset/session_writer.hpp"
#include "fitting/core/delimited_text.hpp"

namespace chaserig::acquisition {
namespace {

namespace fs = std::filesystem;

class SessionFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("chaserig_session_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  SessionPaths paths() const { return {root_, "01", "a", "sim", std::nullopt}; }
  fs::path root_;
};

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST_F(SessionFiles, WritesAndReadsBack) {
  {
    SessionMetadata meta;
    meta.tracking_system_name = "test";
    meta.nominal_rate_hz = 100;
    meta.display = {{"width_px", 10}, {"height_px", 5}, {"width_m", 0.1}, {"height_m", 0.05}};
    SessionWriter w(paths(), meta);
    w.write_sample(0.0, {0.1, 0.2, 0.3}, true);
    w.write_sample(0.01, {0, 0, 0}, false);
    w.write_sample(0.02, {0.4, 0.5, 0.6}, true);
    w.write_event({0, 0.0, 0.5, 0.1, 0.2, 1.0, 2.0, std::nullopt, "", 0, false});
    w.close();
  }
  const auto rec = read_motion(paths().motion_tsv());
  ASSERT_EQ(rec.latency_s.size(), 3u);
  EXPECT_FALSE(rec.valid[1]);
  EXPECT_DOUBLE_EQ(rec.finger_m[2][1], 0.5);
  // Column count equals the channel rows, and the channels are the interface's.
  ASSERT_EQ(rec.channels.size(), 4u);
  EXPECT_EQ(rec.channels[0].name, "latency");
  EXPECT_EQ(rec.channels[0].type, "LATENCY");
  EXPECT_EQ(rec.channels[3].name, "finger_z");
  EXPECT_EQ(rec.channels[3].tracked_point, "finger");
  const std::string first = read_text_file(paths().motion_tsv()).substr(0, 40);
  EXPECT_EQ(split_fields(first.substr(0, first.find('\n')), Delimiter::kTab).size(),
            rec.channels.size());

  const auto j = read_json_file(paths().motion_json());
  for (const char* key :
       {"TaskName", "SamplingFrequency", "TrackingSystemName", "SamplingFrequencyEffective"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_NEAR(j["SamplingFrequencyEffective"].get<double>(), 100.0, 1e-9);
  const auto ev = read_json_file(paths().events_json());
  EXPECT_EQ(ev["ChaseRig"]["Display"]["width_px"], 10);
  EXPECT_EQ(ev["StimulusPresentation"]["ScreenSize"][0], 0.1);
  const auto events = read_events(paths().events_tsv());
  ASSERT_EQ(events.size(), 1u);
  EXPECT_DOUBLE_EQ(events[0].duration_s, 0.5);
  EXPECT_TRUE(fs::exists(root_ / "dataset_description.json"));
  EXPECT_NE(read_text_file(root_ / "participants.tsv").find("sub-01"), std::string::npos);
}

TEST_F(SessionFiles, MeasuredDurationsRewriteTheEventRowsAtClose) {
  const std::vector<TargetEvent> planned = {
      {0, 0.0, 0.5, 0.1, 0.2, 1.0, 2.0, std::nullopt, "", 0, false},
      {1, 0.75, 0.4, 0.3, 0.1, 7.25, 3.5, 42, "", 0, false},
      {2, 1.5, 0.9, 0.05, 0.45, 12.0, 99.5, 43, "", 0, false}};
  {
    SessionWriter w(paths(), SessionMetadata{});
    for (const auto& e : planned) {
      w.finish_last_event(e.onset_s);
      w.write_event(e);
    }
    w.finish_last_event(2.0);  // the session stops before the last target's planned end
    w.close();
  }
  std::string expected = events_header();
  const double measured[] = {0.75, 0.75, 0.5};
  for (std::size_t k = 0; k < planned.size(); ++k) {
    TargetEvent e = planned[k];
    e.duration_s = measured[k];
    expected += event_row(e);
  }
  EXPECT_EQ(read_text_file(paths().events_tsv()), expected);
}

TEST_F(SessionFiles, RefusesToRecordASessionTwice) {
  { SessionWriter w(paths(), {}); }
  EXPECT_THROW(SessionWriter(paths(), {}), std::runtime_error);
}

TEST_F(SessionFiles, ReaderNamesFileAndLine) {
  { SessionWriter w(paths(), {}); }
  const fs::path m = paths().motion_tsv();
  auto message = [&](const std::string& text) {
    write_text(m, text);
    try {
      read_motion(m);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("0.0\t1\t2\t3\n0.1\t1\t2\n").find("_motion.tsv:2: expected 4 columns"),
            std::string::npos);
  EXPECT_NE(message("0.0\t1\t2\t3\n0.1\tx\t2\t3\n").find(":2: bad value 'x' in column finger_x"),
            std::string::npos);
  EXPECT_NE(message("0.5\t1\t2\t3\n0.1\t1\t2\t3\n").find(":2: latency goes backwards"),
            std::string::npos);
  EXPECT_NE(message("0.5\tnan\t2\t3\n").find(":1: bad value 'nan'"), std::string::npos);
}

TEST_F(SessionFiles, TruncatedLastRowOfAnInterruptedRunIsDropped) {
  { SessionWriter w(paths(), {}); }
  write_text(paths().motion_tsv(), "0.0\t1\t2\t3\n0.1\t1\t2\t3\n0.2\t1.5");
  const auto rec = read_motion(paths().motion_tsv());
  EXPECT_EQ(rec.latency_s.size(), 2u);
  ASSERT_EQ(rec.warnings.size(), 1u);
  EXPECT_NE(rec.warnings[0].find("truncated"), std::string::npos);
}

TEST_F(SessionFiles, ColumnsAreFoundThroughChannelsNotPosition) {
  { SessionWriter w(paths(), {}); }
  write_text(paths().channels_tsv(),
             "name\tcomponent\ttype\ttracked_point\tunits\n"
             "finger_z\tz\tPOS\tfinger\tm\nlatency\tn/a\tLATENCY\tn/a\ts\n"
             "finger_y\ty\tPOS\tfinger\tm\nfinger_x\tx\tPOS\tfinger\tm\n");
  write_text(paths().motion_tsv(), "3\t0.5\t2\t1\n");
  const auto rec = read_motion(paths().motion_tsv());
  EXPECT_DOUBLE_EQ(rec.latency_s[0], 0.5);
  EXPECT_EQ(rec.finger_m[0], (std::array<double, 3>{1, 2, 3}));
}

TEST(SessionFormat, RowsOfHugeValuesAreWrittenWhole) {
  // An imported file may hold any finite number; its row must not be cut (a fuzzer found the
  // fixed-size buffer once).
  const std::string row = motion_row(1e30, {4.4e40, -1.0, 0.5}, true);
  EXPECT_EQ(row.back(), '\n');
  const auto fields = split_fields(row.substr(0, row.size() - 1), Delimiter::kTab);
  ASSERT_EQ(fields.size(), 4u);
  double v = 0;
  ASSERT_TRUE(parse_finite_double(fields[1], v)) << fields[1];
  EXPECT_DOUBLE_EQ(v, 4.4e40);
  TargetEvent e;
  e.onset_s = 1e200;
  EXPECT_NE(event_row(e).find("target"), std::string::npos);
}

TEST(JsonFiles, AnOverflowingNumberIsABadFileNamedByPath) {
  // nlohmann reports a number too large for a double as out_of_range, not as a parse error.
  const fs::path p = fs::temp_directory_path() / "chaserig_overflow.json";
  std::ofstream(p) << R"({"RecordingDuration": 1E400})";
  try {
    read_json_file(p);
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ": not valid JSON"), std::string::npos)
        << e.what();
  }
  fs::remove(p);
}

TEST(BidsPaths, RecoversSessionFromMotionPath) {
  const auto p = paths_from_motion_tsv(
      "/d/sub-7/ses-b/motion/sub-7_ses-b_task-chase_tracksys-cam0_motion.tsv");
  EXPECT_EQ(p.subject, "7");
  EXPECT_EQ(p.session, "b");
  EXPECT_EQ(p.tracksys, "cam0");
  EXPECT_EQ(p.dataset, fs::path("/d"));
  EXPECT_THROW(paths_from_motion_tsv("/d/whatever.tsv"), std::invalid_argument);
  EXPECT_THROW(check_bids_label("a-b", "subject"), std::invalid_argument);
  EXPECT_EQ(to_bids_label("camera:0"), "camera0");
}

}  // namespace
}  // namespace chaserig::acquisition
