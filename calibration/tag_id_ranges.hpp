// Which tag36h11 ids the on-screen pattern and the printed board may use: disjoint, so a board
// left in view while the screen is calibrated is never taken for a pattern tag (nor the reverse).
#pragma once

#include <string>

namespace chaserig::calibration {

// The pattern's ids are [0, kPatternIdEnd); a board of the pattern's family starts at or after
// kBoardFirstId. Boards of another family cannot be confused with the pattern at all.
constexpr const char* kPatternFamily = "tag36h11";
constexpr int kPatternIdEnd = 300;
constexpr int kBoardFirstId = kPatternIdEnd;

// True when a tag of `family` with this id can only be a printed board's, never the pattern's.
bool is_board_id(const std::string& family, int id);

// Throws std::invalid_argument naming the overlap when a board of `family` with ids
// [first_id, first_id + count) would share ids with the pattern.
void check_board_ids(const std::string& family, int first_id, int count);

}  // namespace chaserig::calibration
