#include <gtest/gtest.h>
#include <cstdio>
#include "calibration/tag_detector.hpp"
#include "calibration/pattern_layout.hpp"
using namespace chaserig::calibration;
TEST(Probe, Convention) {
  TagFamily fam("tag36h11");
  DisplayGeometry d{400, 300, 0.4, 0.3};
  GridSpec g; g.rows=1; g.cols=2; g.tag_px=80;
  auto layout = layout_grid(d, fam, g);
  auto img = render_layout(layout);
  for (double dec : {1.0, 2.0}) {
  DetectorOptions o; o.decimate=dec;
  TagDetector det(o);
  auto found = det.detect(img);
  for (auto& f : found) {
    auto* t = layout.find(f.id);
    for (int k=0;k<4;++k) printf("dec %g id %d k %d det %.3f %.3f layout %.3f %.3f\n", dec, f.id,k,f.corners_px[k].x,f.corners_px[k].y,t->corners_px[k][0],t->corners_px[k][1]);
  }}
}
