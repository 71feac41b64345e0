#include "constraints/frame.h"

#include "core/component.h"
#include "core/sin_cos.h"

namespace slidebeam {

FrameOffset FrameSpec::offsetAt(double t) const {
  FrameOffset o;
  o.lx = offsetX(t);
  o.ly = offsetY(t);
  o.la = angleAt(t);
  sinCos(o.la, o.sin_la, o.cos_la);
  return o;
}

std::array<double, 3> framePoseAt(const FrameSpec& F, const Eval& e) {
  double qb[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c)
    if (F.body[c] >= 0) qb[c] = e.z[F.body[c]];
  double ox, oy, ang;
  kernels::framePose(F, qb, F.offsetAt(e.t), ox, oy, ang);
  return {ox, oy, ang};
}

}  // namespace slidebeam
