// Markers: a point and an orientation on ground, on a rigid body, or at a beam node
// (design: "all joints are expressed through markers"). The pose and its derivatives
// with respect to the marker's (up to five) local coordinates are templated, so joints
// and force elements get exact tangents by automatic differentiation.
//
// Local coordinates:  body (x, y, φ);  BeamGE2D node (u1, u2, θ);
//                     SlidingBeam2D node (u1, u2, θ, X_{i+1}, X_i) of its domain.
#pragma once
#include <array>
#include <cmath>
#include <string>

#include "core/dof_map.h"
#include "core/time_function.h"

namespace slidebeam {

class Beam2D;
class RigidBody2D;

struct MarkerSpec {
  enum class Kind { Ground, Body, GeNode, SlidingNode };
  Kind kind = Kind::Ground;
  double lx = 0, ly = 0, la = 0;  ///< offset [m] and angle [rad] in the parent frame
  TimeFunctionPtr gx, gy;         ///< ground markers: motion added to (lx, ly)
  // Beam-node data: reference position and angle (GE), beam frame and X weight (SBF).
  double rx = 0, ry = 0, beta = 0, w = 0, ox = 0, oy = 0;
  std::array<CoordId, 5> coords{-1, -1, -1, -1, -1};
  std::array<int, 5> idx{-1, -1, -1, -1, -1};  ///< unified indices (after resolve)
  std::string label;                           ///< for messages

  static MarkerSpec ground(double x, double y, double angle);
  static MarkerSpec body(const RigidBody2D& b, double lx, double ly, double la);
  /// Node of a beam at ξ (must be a node). On a SlidingBeam2D the node's material point
  /// must not be an unknown (its domain's boundaries driven): checked in resolve().
  static MarkerSpec beamNode(const Beam2D& beam, double xi, double lx, double ly, double la);
  /// Unified indices; InputError for a sliding-beam node whose material point is free.
  void resolve(const DofMap& dofs);
};

namespace kernels {

/// Global position (px, py) [m], angle [rad], and their derivatives with respect to the
/// five local coordinates: dp[0..4] (x), dp[5..9] (y), da[0..4].
template <class S>
void markerPose(const MarkerSpec& m, const S* q, double t, S& px, S& py, S& ang, S* dp, S* da) {
  using std::cos;
  using std::sin;
  const S zero = 0.0 * q[0];
  for (int i = 0; i < 5; ++i) dp[i] = dp[5 + i] = da[i] = zero;
  switch (m.kind) {
    case MarkerSpec::Kind::Ground:
      px = zero + m.lx + (m.gx ? m.gx->eval(t).p : 0.0);
      py = zero + m.ly + (m.gy ? m.gy->eval(t).p : 0.0);
      ang = zero + m.la;
      return;
    case MarkerSpec::Kind::Body:
    case MarkerSpec::Kind::GeNode: {
      // Body: (x, y) + R(φ)(lx, ly), φ + la.  GE node: reference + (u1, u2) + R(β + θ)(lx, ly).
      const bool body = m.kind == MarkerSpec::Kind::Body;
      const S a = body ? S(q[2]) : S(q[2] + m.beta);
      const S c = cos(a), s = sin(a);
      const double rx = body ? 0.0 : m.rx, ry = body ? 0.0 : m.ry;
      px = zero + rx + q[0] + c * m.lx - s * m.ly;
      py = zero + ry + q[1] + s * m.lx + c * m.ly;
      ang = a + m.la;
      dp[0] = zero + 1.0;
      dp[5 + 1] = zero + 1.0;
      dp[2] = -s * m.lx - c * m.ly;
      dp[5 + 2] = c * m.lx - s * m.ly;
      da[2] = zero + 1.0;
      return;
    }
    case MarkerSpec::Kind::SlidingNode: {
      // P0 + R(β)((X + u1) e1 + u2 e2) + R(β + θ)(lx, ly), X = X_i + w (X_{i+1} − X_i).
      const double cb = std::cos(m.beta), sb = std::sin(m.beta);
      const S X = q[4] + m.w * (q[3] - q[4]);
      const S a = q[2] + m.beta;
      const S c = cos(a), s = sin(a);
      const S bx = X + q[0], by = q[1];
      px = zero + m.ox + cb * bx - sb * by + c * m.lx - s * m.ly;
      py = zero + m.oy + sb * bx + cb * by + s * m.lx + c * m.ly;
      ang = a + m.la;
      dp[0] = zero + cb;
      dp[1] = zero - sb;
      dp[5 + 0] = zero + sb;
      dp[5 + 1] = zero + cb;
      dp[2] = -s * m.lx - c * m.ly;
      dp[5 + 2] = c * m.lx - s * m.ly;
      dp[3] = zero + cb * m.w;
      dp[4] = zero + cb * (1.0 - m.w);
      dp[5 + 3] = zero + sb * m.w;
      dp[5 + 4] = zero + sb * (1.0 - m.w);
      da[2] = zero + 1.0;
      return;
    }
  }
}

}  // namespace kernels
}  // namespace slidebeam
