// MovingSupport: a support point that holds the material point at a node ξ_k of a
// SlidingBeam2D axially, transversely and/or in rotation relative to a frame (ground,
// moving with time, or a rigid-body marker); see point_on_frame.h for the equations.
//
// When ξ_k is an interior domain boundary and the axial row is active, X_k becomes an
// unknown: the support decides which material point sits on it (a spatially fixed
// section when the frame is fixed, docs/theory.md (T-25)). A `supplyRate` v0 makes X_k
// kinematic instead, X_k(t) = X_k(0) − v0 t: material is fed through the support at v0
// reference length per second (axially moving beams, §7.3). At a free boundary the
// transverse reaction acts on material sliding under the support, which needs the
// concentrated-load term of docs/theory.md §T-5.3 (BoundaryReactionTerm).
//
// A row against a ground frame that fixes one beam coordinate alone (ũ2 when the row's
// direction is the beam's e2 in a frame that does not turn, or θ) at a node whose number
// never changes (an end of the beam outside a mortal domain, or an interior node, which
// pins the mesh) is eliminated like <prescribe> instead (docs/theory.md (T-24a)): an
// index-3 multiplier rings under the trapezoidal rule after a jump in the support's
// prescribed acceleration, the eliminated coordinate's reaction (T-29) does not.
#pragma once
#include <optional>

#include "constraints/boundary_reaction_term.h"
#include "constraints/point_on_frame.h"
#include "core/component.h"

namespace slidebeam {

/// The frame of a spatially fixed section at axial position x [m] along the beam frame's
/// e1 axis (a support that material slides through; `<section>` in a scene).
FrameSpec sectionFrame(const SlidingBeam2D& beam, double x);

class MovingSupport final : public Component {
 public:
  struct Options {
    bool axial = true, transverse = false, rotation = false;
    std::optional<double> supplyRate;  ///< [m/s] of reference length
    /// At a free boundary the transverse reaction is a concentrated load at a variable
    /// boundary: include its term (docs/theory.md §T-5.3) — a frictionless support.
    bool reactionTerm = true;
  };
  /// `xi` must be a node of `beam` (InputError otherwise); at least one row active.
  MovingSupport(std::string name, SlidingBeam2D& beam, double xi, FrameSpec frame, Options opt, DofMap& dofs);
  std::string typeName() const override { return "movingSupport"; }
  /// Drives the coordinates of the rows that (T-24a) eliminates; their multipliers are
  /// switched off.
  void prepare(DofMap& dofs) override;
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  WorkChannel workChannel() const override { return WorkChannel::Support; }
  void draw(const Eval& e, Drawing& d) const override;
  std::string multiplierLabel(int i) const override;
  bool reactionsAreConstraintForces() const override { return true; }
  /// Reactions lambda_axial, lambda_transverse, lambda_rotation [N, N m]: the multipliers
  /// of the active rows (a sensor cannot ask for a row the support does not have); of an
  /// eliminated row, the multiplier it would have, −R_j/(∂C/∂q_j) from (T-29).
  std::vector<std::string> reactionFields() const override;
  bool reactionsNeedResidual() const override { return multiplierRows_ < static_cast<int>(rows_.size()); }
  double reaction(int id, const Eval& e, const double* residual) const override;

 private:
  SlidingBeam2D& beam_;
  int node_, domain_, k_ = -1;  // k_: the domain boundary at the node, or -1
  FrameSpec frame_;
  std::vector<FrameRowKind> rows_;
  // Per row: the coordinate (T-24a) eliminates, or -1 for a multiplier row; ∂C/∂q_j of
  // that coordinate (±1); its unified index (after bind).
  std::vector<CoordId> eliminated_;
  std::vector<double> eliminatedSlope_;
  std::vector<int> eliminatedIndex_;
  int multiplierRows_ = 0;  // rows not eliminated
  MultId mult0_ = -1;
  std::vector<PointOnFrame> pts_;
  std::vector<BlockId> blocks_;
  bool term_ = false;
  BoundaryReactionTerm reaction_;
};

}  // namespace slidebeam
