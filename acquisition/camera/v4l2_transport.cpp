// A V4L2 camera through OpenCV's VideoCapture: a grab thread stamps each frame (the driver's
// buffer timestamp where it is on our clock, else the grab time: FrameStamper), counts drops,
// and feeds a bounded queue that the acquisition thread reads.
#include <unistd.h>

#include <cmath>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <opencv2/videoio.hpp>
#include <thread>

#include "acquisition/camera/camera_devices.hpp"
#include "acquisition/camera/frame_stamper.hpp"
#include "acquisition/camera/frame_transport.hpp"
#include "acquisition/usb/usb_presence.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::acquisition::camera {
namespace {

constexpr std::size_t kQueueFrames = 16;  // a quarter second at 60 fps

class V4l2Transport final : public FrameTransport {
 public:
  V4l2Transport(int index, CameraSettings settings, Clock& clock)
      : index_(index),
        node_("/dev/video" + std::to_string(index)),
        settings_(settings),
        clock_(clock) {}
  ~V4l2Transport() override { close(); }

  void open(TimeNs /*origin_ns*/) override {
    if (thread_.joinable()) {
      {
        std::lock_guard lock(mutex_);
        if (failed_.empty()) return;  // running
      }
      // After a failure: the grab thread has ended; open the camera afresh.
      thread_.join();
      capture_.release();
    }
    if (!std::filesystem::exists(node_)) {
      throw DeviceError("camera:" + std::to_string(index_) + ": no camera at " + node_ +
                        " (chaserig devices lists the cameras present)");
    }
    if (::access(node_.c_str(), R_OK | W_OK) != 0) {
      throw DeviceError("camera:" + std::to_string(index_) + ": no permission to open " + node_ +
                        " (add the user to the 'video' group, then log in again)");
    }
    if (!capture_.open(index_, cv::CAP_V4L2)) {
      const std::string holders = processes_holding(node_);
      throw DeviceError("camera:" + std::to_string(index_) + ": cannot open " + node_ +
                        (holders.empty() ? std::string(" (is it a capture device?)")
                                         : " (busy: held by " + holders + ")"));
    }
    if (!settings_.fourcc.empty()) {
      const auto& f = settings_.fourcc;
      capture_.set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]));
    }
    if (settings_.width > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, settings_.width);
    if (settings_.height > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, settings_.height);
    if (settings_.fps > 0) capture_.set(cv::CAP_PROP_FPS, settings_.fps);
    if (settings_.exposure) {
      capture_.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);  // V4L2_EXPOSURE_MANUAL
      capture_.set(cv::CAP_PROP_EXPOSURE, *settings_.exposure);
    }
    size_ = {static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
             static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT))};
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    stop_ = false;
    failed_.clear();
    thread_ = std::thread([this] { grab_loop(); });
  }

  ReadStatus read(Frame& out, TimeNs timeout_ns) override {
    std::unique_lock lock(mutex_);
    const bool ready = ready_.wait_for(lock, std::chrono::nanoseconds(timeout_ns),
                                       [&] { return !queue_.empty() || !failed_.empty(); });
    if (!queue_.empty()) {
      out = std::move(queue_.front());
      queue_.pop_front();
      return ReadStatus::Ok;
    }
    if (ready && !failed_.empty()) {
      error_ = failed_;
      return ReadStatus::Error;
    }
    return ReadStatus::Timeout;
  }

  void close() override {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    if (thread_.joinable()) thread_.join();
    capture_.release();
    std::lock_guard lock(mutex_);
    queue_.clear();
  }

  std::string error() const override { return error_; }
  bool live() const override { return true; }
  FrameStamp stamp() const override {
    std::lock_guard lock(mutex_);
    return stamp_;
  }
  cv::Size size() const override { return size_; }
  double nominal_fps() const override { return fps_; }
  TransportStats stats() const override {
    std::lock_guard lock(mutex_);
    return stats_;
  }
  std::string name() const override { return node_; }
  DeviceReturn await_return(TimeNs timeout_ns) override {
    if (!presence_) {
      // A USB camera's vid:pid makes libusb's hotplug events prompt; the look is the node.
      const auto [vid, pid] = usb_ids_of(index_);
      presence_ = std::make_unique<usb::UsbPresence>(
          vid, pid, [node = node_] { return ::access(node.c_str(), R_OK | W_OK) == 0; });
    }
    return presence_->await(timeout_ns) ? DeviceReturn::Back : DeviceReturn::Absent;
  }

 private:
  void grab_loop() {
    FrameStamper stamper(fps_);
    cv::Mat image;
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        if (stop_) return;
      }
      if (!capture_.grab() || !capture_.retrieve(image) || image.empty()) {
        std::lock_guard lock(mutex_);
        failed_ = node_ + ": the camera stopped delivering frames";
        ready_.notify_all();
        return;
      }
      Frame f;
      f.grab_ns = clock_.now();
      const auto stamped = stamper.stamp(capture_.get(cv::CAP_PROP_POS_MSEC), f.grab_ns);
      f.time_ns = stamped.time_ns;
      f.number = stamped.number;
      std::lock_guard lock(mutex_);
      stamp_ = stamper.source();
      stats_.camera_dropped += stamped.missed;
      if (queue_.size() >= kQueueFrames) {
        ++stats_.queue_dropped;
        continue;
      }
      f.image = image.clone();
      ++stats_.frames;
      queue_.push_back(std::move(f));
      ready_.notify_one();
    }
  }

  int index_;
  std::string node_;
  CameraSettings settings_;
  Clock& clock_;
  cv::VideoCapture capture_;  // used by the grab thread only, once it runs
  cv::Size size_;
  double fps_ = 0;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Frame> queue_;
  bool stop_ = false;
  std::string failed_;
  FrameStamp stamp_ = FrameStamp::Grab;
  TransportStats stats_;
  std::string error_;
  std::unique_ptr<usb::UsbPresence> presence_;
};

}  // namespace

std::unique_ptr<FrameTransport> v4l2_transport(int index, const CameraSettings& settings,
                                               Clock& clock) {
  return std::make_unique<V4l2Transport>(index, settings, clock);
}

}  // namespace chaserig::acquisition::camera
