// The names of the position frames as channels.tsv's reference_frame column writes them.
#include "acquisition/dataset/position_frame.hpp"

namespace chaserig::acquisition {

const char* to_string(PositionFrame f) {
  switch (f) {
    case PositionFrame::Screen:
      return "screen";
    case PositionFrame::Capture:
      return "capture";
    case PositionFrame::Unknown:
      return "unknown";
  }
  return "unknown";
}

std::optional<PositionFrame> position_frame_from_string(const std::string& s) {
  for (const auto f : {PositionFrame::Screen, PositionFrame::Capture, PositionFrame::Unknown}) {
    if (s == to_string(f)) return f;
  }
  return std::nullopt;
}

}  // namespace chaserig::acquisition
