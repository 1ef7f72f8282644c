// Whether a printed sheet of a given size fits A4 or US Letter paper, as a sentence for `chaserig
// board` to print.
#pragma once

#include <string>

namespace chaserig::experiments {

// e.g. "fits A4 (210 x 297 mm) portrait; does not fit Letter (215.9 x 279.4 mm) in either
// orientation". Printers leave a few millimetres unprinted at the edges: the sheet's own white
// margin absorbs that.
std::string paper_fit(double width_mm, double height_mm);

}  // namespace chaserig::experiments
