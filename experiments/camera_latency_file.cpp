// The latency result as JSON (times in rig-clock nanoseconds and latencies in ms) and the paths
// it is written to.
#include "experiments/camera_latency_file.hpp"

#include <stdexcept>

#include "acquisition/dataset/bids_paths.hpp"

namespace chaserig::experiments {
namespace {

nlohmann::json flash_json(const FlashMeasurement& f) {
  nlohmann::json j = {{"flash", f.index},
                      {"interval_s", f.interval_s},
                      {"flip_time_ns", f.flip_ns},
                      {"seen", f.seen},
                      {"frames_after_flip", f.frames_read}};
  if (f.seen) {
    j["frame_time_ns"] = f.frame_ns;
    j["frame_grab_ns"] = f.grab_ns;
    j["frame_number"] = f.frame_number;
    j["latency_ms"] = static_cast<double>(f.latency_ns()) * 1e-6;
  }
  return j;
}

}  // namespace

nlohmann::json latency_json(const LatencyResult& result, const LatencySetup& setup) {
  const LatencySummary& s = result.summary;
  nlohmann::json flashes = nlohmann::json::array();
  for (const auto& f : result.flashes) flashes.push_back(flash_json(f));
  const LatencyOptions& o = setup.options;
  return {
      {"Measures",
       "from the flip that shows the patch (display flip stamp) to the frame time of the "
       "camera's first frame whose patch brightness crosses the midpoint of the dark and bright "
       "levels, both on the rig clock; resolution one frame period"},
      {"Device", setup.device},
      {"Camera",
       {{"Node", setup.camera},
        {"FrameStamp", setup.frame_stamp},
        {"Size_px", {setup.width_px, setup.height_px}},
        {"NominalFps", setup.nominal_fps},
        {"FramePeriod_ms", result.frame_period_ms}}},
      {"Display",
       {{"FlipStamp", setup.flip_stamp},
        {"NominalRefresh_Hz", setup.refresh_hz},
        {"Fullscreen", setup.fullscreen},
        {"Patch", setup.patch}}},
      {"Procedure",
       {{"Flashes", o.flashes},
        {"Seed", o.seed},
        {"Interval_s", {o.min_interval_s, o.max_interval_s}},
        {"Timeout_s", o.timeout_s},
        {"Settle_s", o.settle_s},
        {"Level_s", o.level_s}}},
      {"Levels",
       {{"Dark", result.dark_level},
        {"Bright", result.bright_level},
        {"Threshold", result.threshold()},
        {"PatchPixels", result.patch_pixels}}},
      {"Summary",
       {{"Seen", s.seen},
        {"Missed", s.missed},
        {"Median_ms", s.median_ms},
        {"IQR_ms", s.p75_ms - s.p25_ms},
        {"P25_ms", s.p25_ms},
        {"P75_ms", s.p75_ms},
        {"SD_ms", s.sd_ms},
        {"Min_ms", s.min_ms},
        {"Max_ms", s.max_ms}}},
      {"Flashes", flashes},
  };
}

std::filesystem::path session_latency_path(const std::filesystem::path& session_dir) {
  const auto dir = session_dir.lexically_normal();
  const auto ses_dir = dir.has_filename() ? dir : dir.parent_path();
  const std::string ses = ses_dir.filename().string();
  const std::string sub = ses_dir.parent_path().filename().string();
  if (ses.rfind("ses-", 0) != 0 || sub.rfind("sub-", 0) != 0) {
    std::string message = session_dir.string();
    message += ": not a session folder (expected DATASET/sub-ID/ses-ID)";
    throw std::invalid_argument(message);
  }
  acquisition::check_bids_label(sub.substr(4), "the folder's subject");
  acquisition::check_bids_label(ses.substr(4), "the folder's session");
  const auto dataset = ses_dir.parent_path().parent_path();
  std::string name = sub;
  name += "_";
  name += ses;
  name += "_camera-latency.json";
  return dataset / "derivatives" / "chaserig-latency" / sub / ses / name;
}

std::filesystem::path folder_latency_path(const std::filesystem::path& dir) {
  return dir / "camera_latency.json";
}

}  // namespace chaserig::experiments
