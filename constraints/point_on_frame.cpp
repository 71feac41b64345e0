#include "constraints/point_on_frame.h"

namespace slidebeam {

PointOnFrame PointOnFrame::make(const SlidingBeam2D& beam, int node, int domain, const FrameSpec& frame,
                                int multIndex) {
  PointOnFrame g;
  const auto& D = beam.domain(domain);
  g.w = (beam.node(node).xi - D.xi0) / (D.xi1 - D.xi0);
  g.ox = beam.origin()[0];
  g.oy = beam.origin()[1];
  const auto e1 = beam.toGlobal(1.0, 0.0);
  g.cb = e1[0];
  g.sb = e1[1];
  g.beta = std::atan2(e1[1], e1[0]);
  for (int c = 0; c < 3; ++c) g.idx[c] = beam.index(node, c);
  g.idx[3] = beam.boundaryIndex(domain + 1);
  g.idx[4] = beam.boundaryIndex(domain);
  for (int c = 0; c < 3; ++c) g.idx[5 + c] = frame.body[c];
  g.idx[8] = multIndex;
  return g;
}

}  // namespace slidebeam
