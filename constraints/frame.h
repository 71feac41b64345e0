// Where a guide or support sits: a frame fixed to ground (optionally moving with given
// functions of time) or to a rigid body. The pose is templated so that body-mounted
// constraints get exact tangents with respect to the body coordinates.
#pragma once
#include <array>
#include <cmath>

#include "core/time_function.h"

namespace slidebeam {

struct FrameSpec {
  /// Local offset (lx, ly) [m] and angle [rad] in the parent frame (ground or body).
  double lx = 0, ly = 0, angle = 0;
  /// Ground motion of the origin and angle, added to the offset (optional).
  TimeFunctionPtr gx, gy, gangle;
  /// Body coordinates (x, y, φ) as unified indices; -1 for ground. Set at bind time.
  std::array<int, 3> body{-1, -1, -1};
  bool onBody() const { return body[0] >= 0; }
};

namespace kernels {

/// Origin (ox, oy) [m] and angle [rad] of the frame, global. qb = body (x, y, φ).
template <class S>
void framePose(const FrameSpec& F, const S* qb, double t, S& ox, S& oy, S& ang) {
  using std::cos;
  using std::sin;
  if (F.onBody()) {
    const S c = cos(qb[2]), s = sin(qb[2]);
    ox = qb[0] + c * F.lx - s * F.ly;
    oy = qb[1] + s * F.lx + c * F.ly;
    ang = qb[2] + F.angle;
    return;
  }
  ox = 0.0 * qb[0] + F.lx + (F.gx ? F.gx->eval(t).p : 0.0);
  oy = 0.0 * qb[0] + F.ly + (F.gy ? F.gy->eval(t).p : 0.0);
  ang = 0.0 * qb[0] + F.angle + (F.gangle ? F.gangle->eval(t).p : 0.0);
}

}  // namespace kernels
}  // namespace slidebeam
