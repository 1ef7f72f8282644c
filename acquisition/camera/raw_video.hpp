// A camera session's raw capture under sourcedata/: the frames (MJPEG in AVI, or a copy of the
// video file a run re-tracked), a frame table (number, ns from the session start) and a sidecar
// with what re-tracking them needs (the URI, the camera model, how frames were stamped).
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <string_view>

#include "acquisition/camera/frame_transport.hpp"
#include "acquisition/dataset/append_file.hpp"

namespace chaserig::acquisition::camera {

// The table and sidecar of a raw video: beside it, same name, .tsv and .json.
std::filesystem::path frame_table_of(const std::filesystem::path& video);
std::filesystem::path sidecar_of(const std::filesystem::path& video);

class RawVideoWriter {
 public:
  // `video`: where the frames go (.avi, encoded here), or, with `source_file`, where that file
  // is copied (frames are then not encoded again). Never overwrites; throws OutputError.
  RawVideoWriter(const std::filesystem::path& video, nlohmann::json sidecar, cv::Size size,
                 double fps, const std::optional<std::filesystem::path>& source_file);
  ~RawVideoWriter();
  // One frame with its time in ns from the session start; throws OutputError.
  void write(const Frame& frame, TimeNs since_start_ns);
  // Finishes the files, adding `facts` (totals) to the sidecar.
  void close(const nlohmann::json& facts);
  const std::filesystem::path& video() const { return video_; }

 private:
  std::filesystem::path video_;
  nlohmann::json sidecar_;
  bool copied_ = false;
  cv::VideoWriter writer_;
  std::unique_ptr<AppendFile> table_;
  std::uint64_t rows_ = 0;
};

struct RawVideo {
  std::filesystem::path video;
  FrameTable table;
  nlohmann::json sidecar;
};

// A frame table's text ("frame<TAB>time_ns" header, one row a frame); `where` names it in
// messages. A last row without its newline (a killed run's) is dropped. Throws InputError.
FrameTable parse_frame_table(std::string_view text, const std::string& where);

// True for a video with a ChaseRig camera sidecar beside it.
bool is_raw_video(const std::filesystem::path& path);
// Throws InputError naming the file and line of a table or sidecar that is malformed.
RawVideo read_raw_video(const std::filesystem::path& video);

}  // namespace chaserig::acquisition::camera
