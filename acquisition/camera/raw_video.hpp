// A camera session's raw capture under sourcedata/: the frames (MJPEG in AVI, or a copy of the
// video file a run re-tracked), a frame table (number, ns from the session start) and a sidecar
// with what re-tracking them needs (the URI, the camera model, how frames were stamped).
#pragma once

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <string_view>
#include <thread>

#include "acquisition/camera/frame_transport.hpp"
#include "acquisition/dataset/append_file.hpp"

namespace chaserig::acquisition::camera {

// The table and sidecar of a raw video: beside it, same name, .tsv and .json.
std::filesystem::path frame_table_of(const std::filesystem::path& video);
std::filesystem::path sidecar_of(const std::filesystem::path& video);

// Frames are encoded on a thread of its own, so the raw copy never delays a sample; a disk that
// cannot keep up loses raw frames (counted), never samples.
class RawVideoWriter {
 public:
  // `video`: where the frames go (.avi, encoded here), or, with `source_file`, where that file
  // is copied (frames are then not encoded again). Never overwrites; throws OutputError.
  RawVideoWriter(const std::filesystem::path& video, nlohmann::json sidecar, cv::Size size,
                 double fps, const std::optional<std::filesystem::path>& source_file);
  ~RawVideoWriter();
  // Queues one frame (its image is shared, not copied: a transport delivers a new image every
  // frame) with its time in ns from the session start; throws OutputError once writing failed.
  void write(const Frame& frame, TimeNs since_start_ns);
  // Writes what is queued and finishes the files, adding `facts` (totals) to the sidecar.
  void close(const nlohmann::json& facts);
  const std::filesystem::path& video() const { return video_; }

 private:
  void drain();  // the writer thread
  void store(const Frame& frame, TimeNs since_start_ns);

  std::filesystem::path video_;
  nlohmann::json sidecar_;
  bool copied_ = false;
  cv::VideoWriter writer_;
  std::unique_ptr<AppendFile> table_;
  std::uint64_t rows_ = 0;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<Frame, TimeNs>> queue_;
  bool closing_ = false;
  std::string failed_;         // the writer thread's error
  std::uint64_t skipped_ = 0;  // frames the full queue had no room for
  std::thread thread_;
};

struct RawVideo {
  std::filesystem::path video;
  FrameTable table;
  nlohmann::json sidecar;
};

// A frame table's text ("frame<TAB>time_ns" header, one row a frame); `where` names it in
// messages. A last row without its newline (a killed run's) is dropped. Throws InputError.
FrameTable parse_frame_table(std::string_view text, const std::string& where);

// The sidecar of a video with a ChaseRig camera sidecar beside it, else nullopt.
std::optional<nlohmann::json> raw_sidecar(const std::filesystem::path& path);
// A one-camera raw capture (a stereo pair's halves have a "Stereo" rig in their sidecar).
bool is_raw_video(const std::filesystem::path& path);
// Throws InputError naming the file and line of a table or sidecar that is malformed.
RawVideo read_raw_video(const std::filesystem::path& video);

}  // namespace chaserig::acquisition::camera
