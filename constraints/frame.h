// Where a guide or support sits: a frame fixed to ground (optionally moving with given
// functions of time) or to a rigid body. The pose is templated so that body-mounted
// constraints get exact tangents with respect to the body coordinates.
#pragma once
#include <array>
#include <cmath>

#include "core/dof_map.h"
#include "core/time_function.h"

namespace slidebeam {

/// The frame's offset (lx, ly) [m] and angle la [rad] in its parent at one time, with
/// cos la and sin la: evaluated once per residual or matrix of a component, not once per
/// row (each evaluation runs the time functions; a guide has a row per node inside it).
struct FrameOffset {
  double lx = 0, ly = 0, la = 0, cos_la = 1, sin_la = 0;
};

struct FrameSpec {
  /// Local offset (lx, ly) [m] and angle [rad] in the parent frame (ground or body).
  double lx = 0, ly = 0, angle = 0;
  /// Motion of the origin and angle added to the offset, in the parent frame (optional):
  /// a moving ground support, or a slider moving along a body.
  TimeFunctionPtr gx, gy, gangle;
  /// Body coordinates (x, y, φ); -1 for ground.
  std::array<CoordId, 3> bodyCoords{-1, -1, -1};
  /// Their unified indices, set by resolve().
  std::array<int, 3> body{-1, -1, -1};
  bool onBody() const { return bodyCoords[0] >= 0; }
  /// A frame fixed to ground at (x, y) [m] with angle [rad].
  static FrameSpec ground(double x, double y, double angle) {
    FrameSpec f;
    f.lx = x;
    f.ly = y;
    f.angle = angle;
    return f;
  }
  /// A frame on a rigid body with coordinates (x, y, φ) `body`, at (lx, ly) [m] and angle
  /// [rad] in the body frame.
  static FrameSpec onBodyAt(std::array<CoordId, 3> body, double lx, double ly, double angle) {
    FrameSpec f = ground(lx, ly, angle);
    f.bodyCoords = body;
    return f;
  }
  void resolve(const DofMap& dofs) {
    for (int c = 0; c < 3; ++c) body[c] = bodyCoords[c] >= 0 ? dofs.index(bodyCoords[c]) : -1;
  }
  /// The local offset at time t.
  double offsetX(double t) const { return lx + (gx ? gx->value(t) : 0.0); }
  double offsetY(double t) const { return ly + (gy ? gy->value(t) : 0.0); }
  double angleAt(double t) const { return angle + (gangle ? gangle->value(t) : 0.0); }
  /// All three at time t (frame.cpp).
  FrameOffset offsetAt(double t) const;
};

struct Eval;

namespace kernels {

/// Origin (ox, oy) [m] and angle [rad] of the frame, global, for the offset o at the
/// current time. qb = body (x, y, φ).
template <class S>
void framePose(const FrameSpec& F, const S* qb, const FrameOffset& o, S& ox, S& oy, S& ang) {
  using std::cos;
  using std::sin;
  if (F.onBody()) {
    const S c = cos(qb[2]), s = sin(qb[2]);
    ox = qb[0] + c * o.lx - s * o.ly;
    oy = qb[1] + s * o.lx + c * o.ly;
    ang = qb[2] + o.la;
    return;
  }
  ox = 0.0 * qb[0] + o.lx;
  oy = 0.0 * qb[0] + o.ly;
  ang = 0.0 * qb[0] + o.la;
}

}  // namespace kernels

/// Origin and angle of the frame at the state of e (double precision, for drawing).
std::array<double, 3> framePoseAt(const FrameSpec& F, const Eval& e);

}  // namespace slidebeam
