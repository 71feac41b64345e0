// Markers: a point and an orientation attached to ground, to a rigid body or to a beam
// node, through which joints and force elements act. The marker knows nothing of what
// it is attached to: every host describes its attachment point as an Attachment, a pose
// that is affine in up to five local coordinates q (docs/theory.md, eq. (T-40)):
//
//     p(q) = c + G q,   α(q) = α0 + g·q,
//
// and the marker adds its offset l and angle α_l in the host's frame:
//
//     p_m = p(q) + R(α(q)) l,   α_m = α(q) + α_l.
//
// A rigid body (q = x, y, φ), a BeamGE2D node (u1, u2, θ) and a SlidingBeam2D node
// (u1, u2, θ, X_{i+1}, X_i) are all of this form, so a new element gets markers by
// implementing Attachable; no code here changes. The pose and its derivatives are
// templated, so joints and force elements get exact tangents by automatic
// differentiation.
#pragma once
#include <array>
#include <cmath>
#include <string>

#include "core/dof_map.h"
#include "core/time_function.h"

namespace slidebeam {

/// A host's attachment point: p = c + G q, α = α0 + g·q in the global frame [m, rad].
struct Attachment {
  std::array<CoordId, 5> coords{-1, -1, -1, -1, -1};    ///< local coordinates q (-1: unused)
  double c[2] = {0, 0};                                 ///< position at q = 0 [m]
  double G[2][5] = {{0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}};  ///< ∂p/∂q
  double a0 = 0;                                        ///< angle at q = 0 [rad]
  double g[5] = {0, 0, 0, 0, 0};                        ///< ∂α/∂q
  /// Coordinates that must be driven (eliminated) for a marker to be valid here, with
  /// the reason given when one is not (a sliding-beam node whose material point is an
  /// unknown: the force would act on sliding material, docs/theory.md §T-5.3).
  std::array<bool, 5> mustBeDriven{false, false, false, false, false};
  std::string requirement;
  std::string label;  ///< for messages ("rigidBody 'hub'")
};

/// Something markers can attach to. `xi` locates the point on the host (a beam's
/// parameter coordinate; ignored by a rigid body). Throws InputError when there is no
/// attachment point at xi (not a node, for example).
class Attachable {
 public:
  virtual ~Attachable() = default;
  virtual Attachment attachmentAt(double xi) const = 0;
};

struct MarkerSpec {
  Attachment host;                             ///< ground when host.coords are all -1
  double lx = 0, ly = 0, la = 0;               ///< offset [m] and angle [rad] in the host frame
  TimeFunctionPtr gx, gy;                      ///< ground markers: motion added to (lx, ly)
  std::array<int, 5> idx{-1, -1, -1, -1, -1};  ///< unified indices (after resolve)
  std::string label;                           ///< for messages

  static MarkerSpec ground(double x, double y, double angle);
  /// A marker at `host` with offset (lx, ly) and angle la in the host's frame.
  static MarkerSpec on(const Attachment& host, double lx, double ly, double la);
  bool onGround() const;
  /// Unified indices; InputError when a coordinate the host requires driven is free.
  void resolve(const DofMap& dofs);
};

namespace kernels {

/// Global position (px, py) [m], angle [rad], and their derivatives with respect to the
/// five local coordinates: dp[0..4] (x), dp[5..9] (y), da[0..4] (docs/theory.md (T-40)).
template <class S>
void markerPose(const MarkerSpec& m, const S* q, double t, S& px, S& py, S& ang, S* dp, S* da) {
  using std::cos;
  using std::sin;
  const Attachment& h = m.host;
  const S zero = 0.0 * q[0];
  S bx = zero + h.c[0] + (m.gx ? m.gx->value(t) : 0.0), by = zero + h.c[1] + (m.gy ? m.gy->value(t) : 0.0);
  S a = zero + h.a0;
  for (int i = 0; i < 5; ++i) {
    if (h.coords[i] < 0) continue;
    if (h.G[0][i] != 0.0) bx += h.G[0][i] * q[i];
    if (h.G[1][i] != 0.0) by += h.G[1][i] * q[i];
    if (h.g[i] != 0.0) a += h.g[i] * q[i];
  }
  const S c = cos(a), s = sin(a);
  const S ox = c * m.lx - s * m.ly, oy = s * m.lx + c * m.ly;  // R(α) l
  px = bx + ox;
  py = by + oy;
  ang = a + m.la;
  for (int i = 0; i < 5; ++i) {
    dp[i] = zero + h.G[0][i] - h.g[i] * oy;
    dp[5 + i] = zero + h.G[1][i] + h.g[i] * ox;
    da[i] = zero + h.g[i];
  }
}

}  // namespace kernels
}  // namespace slidebeam
