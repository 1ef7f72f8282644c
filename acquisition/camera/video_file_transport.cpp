// Frames of a video file, timed by a frame table or by the container, on the rig clock.
#include <filesystem>
#include <opencv2/videoio.hpp>

#include "acquisition/camera/frame_transport.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::acquisition::camera {

const char* to_string(FrameStamp s) {
  switch (s) {
    case FrameStamp::Driver:
      return "driver (V4L2 buffer timestamp, start of exposure)";
    case FrameStamp::Grab:
      return "grab (rig clock when the frame arrived)";
    case FrameStamp::File:
      return "file (the video's own frame times)";
  }
  return "unknown";
}

namespace {

class VideoFileTransport final : public FrameTransport {
 public:
  VideoFileTransport(std::string path, Clock& clock, std::optional<FrameTable> table)
      : path_(std::move(path)), clock_(clock), table_(std::move(table)) {}

  void open(TimeNs origin_ns) override {
    if (!origin_) origin_ = origin_ns;
    if (capture_.isOpened()) return;
    // A file is input, not a device: what is wrong with it is the user's to fix (exit 3).
    if (!std::filesystem::is_regular_file(path_)) throw InputError(path_ + ": no such video file");
    if (!capture_.open(path_, cv::CAP_FFMPEG)) {
      throw InputError(path_ + ": cannot read it as a video (FFmpeg could not open it)");
    }
    size_ = {static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
             static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT))};
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (size_.area() <= 0) throw InputError(path_ + ": the video has no frame size");
  }

  ReadStatus read(Frame& out, TimeNs /*timeout_ns*/) override {
    if (!capture_.isOpened()) {
      error_ = path_ + ": read before open";
      return ReadStatus::Error;
    }
    // A new image every frame (never decoded into the last one's): the raw writer may still
    // hold the last.
    cv::Mat image;
    if (!capture_.read(image) || image.empty()) return ReadStatus::EndOfStream;
    out.image = image;
    if (table_ && next_ >= table_->times_ns.size()) {
      error_ = path_ + ": the video has more frames than its frame table (" +
               std::to_string(table_->times_ns.size()) + ")";
      return ReadStatus::Error;
    }
    TimeNs t = 0;
    std::uint64_t number = next_;
    if (table_) {
      t = table_->times_ns[next_];
      number = table_->numbers[next_];
    } else {
      // The container's times (ms); a file without usable ones counts frames at its rate.
      const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
      t = ns_from_seconds(ms * 1e-3);
      if (next_ > 0 && t <= last_) {
        t = fps_ > 0 ? ns_from_seconds(static_cast<double>(next_) / fps_) : last_ + 1;
      }
    }
    last_ = t;
    out.time_ns = *origin_ + t;
    out.number = number;
    ++next_;
    clock_.sleep_until(out.time_ns);
    out.grab_ns = clock_.now();
    ++stats_.frames;
    return ReadStatus::Ok;
  }

  void close() override { capture_.release(); }
  std::string error() const override { return error_; }
  bool live() const override { return false; }
  FrameStamp stamp() const override { return FrameStamp::File; }
  cv::Size size() const override { return size_; }
  double nominal_fps() const override { return fps_; }
  TransportStats stats() const override { return stats_; }
  std::string name() const override { return path_; }

 private:
  std::string path_;
  Clock& clock_;
  std::optional<FrameTable> table_;
  cv::VideoCapture capture_;
  std::optional<TimeNs> origin_;
  cv::Size size_;
  double fps_ = 0;
  std::size_t next_ = 0;
  TimeNs last_ = 0;
  TransportStats stats_;
  std::string error_;
};

}  // namespace

std::unique_ptr<FrameTransport> video_file_transport(const std::string& path, Clock& clock,
                                                     std::optional<FrameTable> table) {
  return std::make_unique<VideoFileTransport>(path, clock, std::move(table));
}

}  // namespace chaserig::acquisition::camera
