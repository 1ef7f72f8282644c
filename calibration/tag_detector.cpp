// Wraps apriltag_detector_t: owns the detector, converts image and detections both ways, and moves
// corners from libapriltag's pixel convention to OpenCV's.
#include "calibration/tag_detector.hpp"

#include <apriltag.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace chaserig::calibration {

TagDetector::TagDetector(const DetectorOptions& options)
    : options_(options), family_(options.family), detector_(apriltag_detector_create()) {
  if (options.decimate < 1.0) throw std::invalid_argument("detector decimate must be >= 1");
  if (options.threads < 1) throw std::invalid_argument("detector threads must be >= 1");
  if (options.max_hamming < 0 || options.max_hamming > 3) {
    throw std::invalid_argument("detector max_hamming must be 0..3");
  }
  detector_->quad_decimate = static_cast<float>(options.decimate);
  detector_->nthreads = options.threads;
  detector_->refine_edges = options.refine_edges;
  detector_->quad_sigma = static_cast<float>(options.blur_sigma);
  detector_->decode_sharpening = options.decode_sharpening;
  apriltag_detector_add_family_bits(detector_, family_.raw(), options.max_hamming);
}

TagDetector::~TagDetector() { apriltag_detector_destroy(detector_); }

std::vector<TagDetection> TagDetector::detect(const cv::Mat& gray) const {
  if (gray.type() != CV_8UC1 || gray.empty()) {
    throw std::invalid_argument("tag detection needs a non-empty 8-bit grey image");
  }
  // libapriltag only reads the buffer; the const_cast does not let it write through.
  image_u8_t image{gray.cols, gray.rows, static_cast<int32_t>(gray.step[0]),
                   const_cast<uint8_t*>(gray.ptr<uint8_t>())};
  zarray_t* found = apriltag_detector_detect(detector_, &image);
  std::vector<TagDetection> detections;
  detections.reserve(static_cast<size_t>(zarray_size(found)));
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    TagDetection out;
    out.id = det->id;
    out.hamming = det->hamming;
    out.decision_margin = det->decision_margin;
    for (size_t k = 0; k < 4; ++k) {
      out.corners_px[k] = {det->p[k][0] - kAprilTagToOpenCvPx, det->p[k][1] - kAprilTagToOpenCvPx};
    }
    out.center_px = {det->c[0] - kAprilTagToOpenCvPx, det->c[1] - kAprilTagToOpenCvPx};
    detections.push_back(out);
  }
  apriltag_detections_destroy(found);
  std::sort(detections.begin(), detections.end(), [](const TagDetection& a, const TagDetection& b) {
    if (a.id != b.id) return a.id < b.id;
    if (a.corners_px[0].x != b.corners_px[0].x) return a.corners_px[0].x < b.corners_px[0].x;
    return a.corners_px[0].y < b.corners_px[0].y;
  });
  return detections;
}

cv::Mat read_gray_image(const std::string& path) {
  // Checked first: imread would also print its own warning for a missing file.
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": no such file");
  cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw std::runtime_error(path + ": cannot read image");
  return image;
}

}  // namespace chaserig::calibration
