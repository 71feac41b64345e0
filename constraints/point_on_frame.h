// The material point at a node ξ_j of a SlidingBeam2D held relative to a frame
// (ground or rigid body), one scalar row at a time (docs/theory.md §T-6.1, (T-24)):
//
//   axial:      d·(r − o) = 0,   transverse: n·(r − o) = 0,   rotation: β + θ − α = 0,
//
// r = P0 + R(β)((X(ξ_j) + ũ1) e1 + ũ2 e2), X(ξ_j) = X_i + w (X_{i+1} − X_i); o, α the
// frame origin and angle, d = (cos α, sin α), n = (−sin α, cos α). Shared by
// MovingSupport and PrismaticGuide.
#pragma once
#include <array>
#include <cmath>

#include "constraints/frame.h"
#include "core/dof_map.h"
#include "core/sparse_assembler.h"
#include "elements/sliding_beam2d.h"

namespace slidebeam {

enum class FrameRowKind { Axial = 0, Transverse = 1, Rotation = 2 };

struct PointOnFrame {
  /// Local layout: u1, u2, θ, X_{i+1}, X_i, body x, y, φ, λ.
  static constexpr int N = 9;
  double w = 0;                                     ///< X(ξ_j) weight of X_{i+1}
  double ox = 0, oy = 0, cb = 1, sb = 0, beta = 0;  ///< beam frame
  std::array<int, N> idx{};

  /// Binds node `node` of `beam` (domain `domain`) with multiplier `mult` to `frame`.
  static PointOnFrame make(const SlidingBeam2D& beam, int node, int domain, const FrameSpec& frame, int multIndex);
};

namespace kernels {

/// C and ∂C/∂x of one row; x = (u1, u2, θ, a, b, xb, yb, φb); o = F.offsetAt(t).
template <class S>
void pointOnFrameRow(const PointOnFrame& g, const FrameSpec& F, const FrameOffset& o, FrameRowKind kind, const S* x,
                     S& C, S* dC) {
  using std::cos;
  using std::sin;
  for (int i = 0; i < PointOnFrame::N - 1; ++i) dC[i] = 0.0 * x[0];
  S ox, oy, ang;
  framePose(F, x + 5, o, ox, oy, ang);
  if (kind == FrameRowKind::Rotation) {
    C = g.beta + x[2] - ang;
    dC[2] = 1.0 + 0.0 * x[0];
    if (F.onBody()) dC[7] = -1.0 + 0.0 * x[0];
    return;
  }
  const bool ax = kind == FrameRowKind::Axial;
  const S X = x[4] + g.w * (x[3] - x[4]);
  const S rb0 = X + x[0], rb1 = x[1];
  const S dx = ox - g.ox, dy = oy - g.oy;
  const S ob0 = g.cb * dx + g.sb * dy, ob1 = -g.sb * dx + g.cb * dy;
  // The axis angle in the beam frame, al = ang − β. On ground it is the same for every
  // state: cos and sin from those of la and β (no trigonometry per row).
  S cal, sal;
  if (F.onBody()) {
    const S al = ang - g.beta;
    cal = cos(al);
    sal = sin(al);
  } else {
    cal = 0.0 * x[0] + (o.cos_la * g.cb + o.sin_la * g.sb);
    sal = 0.0 * x[0] + (o.sin_la * g.cb - o.cos_la * g.sb);
  }
  const S e0 = ax ? cal : S(-sal);
  const S e1 = ax ? sal : cal;
  C = e0 * (rb0 - ob0) + e1 * (rb1 - ob1);
  dC[0] = e0;
  dC[1] = e1;
  dC[3] = e0 * g.w;
  dC[4] = e0 * (1.0 - g.w);
  if (F.onBody()) {
    // ∂/∂(xb, yb) = −e·R(β)ᵀ; ∂/∂φ through the axis angle and the offset of the origin.
    const S de0 = ax ? S(-sal) : S(-cal);
    const S de1 = ax ? cal : S(-sal);
    const S c = cos(x[7]), s = sin(x[7]);
    const S dox = -s * o.lx - c * o.ly, doy = c * o.lx - s * o.ly;
    dC[5] = -(e0 * g.cb - e1 * g.sb);
    dC[6] = -(e0 * g.sb + e1 * g.cb);
    const S dob0 = g.cb * dox + g.sb * doy, dob1 = -g.sb * dox + g.cb * doy;
    dC[7] = de0 * (rb0 - ob0) + de1 * (rb1 - ob1) - e0 * dob0 - e1 * dob1;
  }
}

}  // namespace kernels

/// Rows against a ground frame are linear in the coordinates (no geometric stiffness):
/// only the gradient row and column enter the matrix.
inline SparseAssembler::Shape shapeFor(const FrameSpec& F) {
  return F.onBody() ? SparseAssembler::Shape::Dense : SparseAssembler::Shape::Arrow;
}

/// Kernel object for rowResidual / rowJacobian, for the offset o of F at the time of the
/// evaluation (rowResidual's t is not used again).
struct PointOnFrameRow {
  const PointOnFrame& g;
  const FrameSpec& F;
  FrameRowKind kind;
  const FrameOffset& o;
  template <class S>
  void operator()(const S* x, double, S& C, S* dC) const {
    kernels::pointOnFrameRow(g, F, o, kind, x, C, dC);
  }
};

}  // namespace slidebeam
