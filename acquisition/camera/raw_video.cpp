// Writing and reading a camera raw capture: MJPEG frames (a few ms a VGA frame on one core, where
// lossless FFV1 takes eight times as long: bench_camera), the frame table, the sidecar.
#include "acquisition/camera/raw_video.hpp"

#include <charconv>
#include <opencv2/imgproc.hpp>

#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::acquisition::camera {
namespace fs = std::filesystem;

namespace {
constexpr const char* kSidecarKey = "ChaseRigCameraRaw";
constexpr std::size_t kQueueFrames = 120;  // two seconds at 60 fps
}  // namespace

fs::path frame_table_of(const fs::path& video) { return fs::path(video).replace_extension(".tsv"); }
fs::path sidecar_of(const fs::path& video) { return fs::path(video).replace_extension(".json"); }

RawVideoWriter::RawVideoWriter(const fs::path& video, nlohmann::json sidecar, cv::Size size,
                               double fps, const std::optional<fs::path>& source_file)
    : video_(video), sidecar_(std::move(sidecar)) {
  std::error_code ec;
  fs::create_directories(video.parent_path(), ec);
  if (fs::exists(video) || fs::exists(frame_table_of(video))) {
    throw OutputError(video.string() + ": a raw capture is already there (never overwritten)");
  }
  table_ = std::make_unique<AppendFile>(frame_table_of(video));
  table_->append("frame\ttime_ns\n");
  if (source_file) {
    fs::copy_file(*source_file, video, ec);
    if (ec) throw OutputError(video.string() + ": cannot copy the video there: " + ec.message());
    copied_ = true;
  } else if (!writer_.open(video.string(), cv::CAP_FFMPEG,
                           cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps > 0 ? fps : 30.0, size,
                           true)) {
    throw OutputError(video.string() + ": cannot write MJPEG video there (FFmpeg)");
  }
  sidecar_[kSidecarKey] = {{"Frames", video.filename().string()},
                           {"FrameTable", frame_table_of(video).filename().string()},
                           {"Encoding", copied_ ? "the re-tracked file, copied" : "MJPEG (AVI)"}};
  write_json_atomically(sidecar_of(video), sidecar_);
  thread_ = std::thread([this] { drain(); });
}

RawVideoWriter::~RawVideoWriter() {
  try {
    if (table_) close({});
  } catch (...) {
    // close() reports a failure when called explicitly.
  }
}

void RawVideoWriter::write(const Frame& frame, TimeNs since_start_ns) {
  std::lock_guard lock(mutex_);
  if (!failed_.empty()) throw OutputError(failed_);
  if (queue_.size() >= kQueueFrames) {
    ++skipped_;
    return;
  }
  queue_.emplace_back(frame, since_start_ns);
  wake_.notify_one();
}

void RawVideoWriter::drain() {
  for (;;) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;  // closing, and everything written
    auto [frame, t] = std::move(queue_.front());
    queue_.pop_front();
    if (!failed_.empty()) continue;
    lock.unlock();
    try {
      store(frame, t);
    } catch (const std::exception& e) {
      lock.lock();
      failed_ = e.what();
    }
  }
}

void RawVideoWriter::store(const Frame& frame, TimeNs since_start_ns) {
  if (!copied_) {
    if (frame.image.channels() == 3) {
      writer_.write(frame.image);
    } else {
      cv::Mat bgr;
      cv::cvtColor(frame.image, bgr, cv::COLOR_GRAY2BGR);
      writer_.write(bgr);
    }
  }
  std::string row = std::to_string(frame.number);
  row += '\t';
  row += std::to_string(since_start_ns);
  row += '\n';
  table_->append(row);
  // Handed to the kernel every few frames, so a killed run's table covers its video.
  if (++rows_ % 8 == 0) table_->flush();
}

void RawVideoWriter::close(const nlohmann::json& facts) {
  if (!table_) return;
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    wake_.notify_one();
  }
  if (thread_.joinable()) thread_.join();
  writer_.release();
  table_->close();
  table_.reset();
  for (const auto& [k, v] : facts.items()) sidecar_[kSidecarKey][k] = v;
  sidecar_[kSidecarKey]["FramesNotKept"] = skipped_;
  write_json_atomically(sidecar_of(video_), sidecar_);
  if (!failed_.empty()) throw OutputError(video_.string() + ": " + failed_);
}

std::optional<nlohmann::json> raw_sidecar(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || !fs::is_regular_file(sidecar_of(path), ec)) {
    return std::nullopt;
  }
  if (path.extension() == ".json" || path.extension() == ".tsv") return std::nullopt;
  try {
    auto sidecar = read_json_file(sidecar_of(path));
    if (sidecar.is_object() && sidecar.contains(kSidecarKey)) return sidecar;
  } catch (const std::exception&) {
    // Not a sidecar of ours: not a raw capture.
  }
  return std::nullopt;
}

bool is_raw_video(const fs::path& path) {
  const auto sidecar = raw_sidecar(path);
  return sidecar && !sidecar->contains("Stereo");
}

FrameTable parse_frame_table(std::string_view text, const std::string& where) {
  FrameTable table;
  std::size_t at = 0;
  for (int n = 1; at < text.size(); ++n) {
    const std::size_t nl = text.find('\n', at);
    // A killed run's last row may be torn: a row is whole once its newline is written.
    if (nl == std::string_view::npos) break;
    const std::string_view line = text.substr(at, nl - at);
    at = nl + 1;
    if (n == 1 || line.empty()) continue;  // the header
    const auto tab = line.find('\t');
    std::uint64_t number = 0;
    TimeNs t = 0;
    const char* end = line.data() + line.size();
    const bool ok =
        tab != std::string_view::npos &&
        std::from_chars(line.data(), line.data() + tab, number).ptr == line.data() + tab &&
        std::from_chars(line.data() + tab + 1, end, t).ptr == end;
    if (!ok) {
      std::string msg = where;
      msg += ":";
      msg += std::to_string(n);
      msg += ": expected 'FRAME<TAB>TIME_NS', got '";
      msg += line.substr(0, 80);
      msg += "'";
      throw InputError(msg);
    }
    if (!table.times_ns.empty() && (t < table.times_ns.back() || number <= table.numbers.back())) {
      throw InputError(where + ":" + std::to_string(n) + ": frames out of order");
    }
    table.numbers.push_back(number);
    table.times_ns.push_back(t);
  }
  return table;
}

RawVideo read_raw_video(const fs::path& video) {
  RawVideo raw;
  raw.video = video;
  raw.sidecar = read_json_file(sidecar_of(video));
  const fs::path table = frame_table_of(video);
  if (!fs::is_regular_file(table)) {
    throw InputError(table.string() + ": the frame table of " + video.filename().string() +
                     " is missing");
  }
  raw.table = parse_frame_table(read_text_file(table), table.string());
  return raw;
}

}  // namespace chaserig::acquisition::camera
