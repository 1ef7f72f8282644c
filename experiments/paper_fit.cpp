// Each paper is tried upright, then turned.
#include "experiments/paper_fit.hpp"

namespace chaserig::experiments {

std::string paper_fit(double width_mm, double height_mm) {
  struct Paper {
    const char* name;
    double width_mm, height_mm;
  };
  static const Paper kPapers[] = {{"A4 (210 x 297 mm)", 210.0, 297.0},
                                  {"Letter (215.9 x 279.4 mm)", 215.9, 279.4}};
  std::string out;
  for (const auto& p : kPapers) {
    if (!out.empty()) out += "; ";
    if (width_mm <= p.width_mm && height_mm <= p.height_mm) {
      out += "fits ";
      out += p.name;
      out += " portrait";
    } else if (width_mm <= p.height_mm && height_mm <= p.width_mm) {
      out += "fits ";
      out += p.name;
      out += " landscape";
    } else {
      out += "does not fit ";
      out += p.name;
      out += " in either orientation";
    }
  }
  return out;
}

}  // namespace chaserig::experiments
