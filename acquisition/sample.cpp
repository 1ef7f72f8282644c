// Names of read statuses for messages.
#include "acquisition/sample.hpp"

namespace chaserig::acquisition {

const char* to_string(ReadStatus s) {
  switch (s) {
    case ReadStatus::Ok:
      return "ok";
    case ReadStatus::Timeout:
      return "timeout";
    case ReadStatus::EndOfStream:
      return "end of stream";
    case ReadStatus::Error:
      return "error";
  }
  return "unknown";
}

}  // namespace chaserig::acquisition
