// The id split between pattern and board, and the refusal of a board that would cross it.
#include "calibration/tag_id_ranges.hpp"

#include <stdexcept>

namespace chaserig::calibration {

bool is_board_id(const std::string& family, int id) {
  return family == kPatternFamily && id >= kBoardFirstId;
}

void check_board_ids(const std::string& family, int first_id, int count) {
  if (family != kPatternFamily || first_id >= kBoardFirstId) return;
  std::string why = "--first-id ";
  why += std::to_string(first_id);
  why += ": board ids ";
  why += std::to_string(first_id);
  why += "-";
  why += std::to_string(first_id + count - 1);
  why += " overlap the on-screen pattern's ";
  why += kPatternFamily;
  why += " ids 0-";
  why += std::to_string(kPatternIdEnd - 1);
  why += " (a board in view would be taken for the screen); use --first-id ";
  why += std::to_string(kBoardFirstId);
  why += " or more, or another --family";
  throw std::invalid_argument(why);
}

}  // namespace chaserig::calibration
