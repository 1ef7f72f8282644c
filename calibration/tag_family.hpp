// An AprilTag family from Debian's libapriltag 3.3, chosen by name ("tag36h11"...), owned here
// and freed with the family's own destroy function.
#pragma once

#include <memory>
#include <string>
#include <vector>

struct apriltag_family;

namespace chaserig::calibration {

class TagFamily {
 public:
  // Throws std::runtime_error naming the known families when `name` is not one of them.
  explicit TagFamily(const std::string& name);

  const std::string& name() const { return name_; }
  int code_count() const;
  // Edge length in modules of the square whose corners the detector reports (the black border of
  // tag36h11: 8 modules). "Tag size" everywhere in ChaseRig means this square.
  int border_modules() const;
  // Edge length in modules of the whole bitmap, including the outer quiet ring (tag36h11: 10).
  int total_modules() const;

  apriltag_family* raw() const { return family_.get(); }

  static std::vector<std::string> known_names();

 private:
  std::string name_;
  std::unique_ptr<apriltag_family, void (*)(apriltag_family*)> family_;
};

}  // namespace chaserig::calibration
