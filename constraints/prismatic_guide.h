// PrismaticGuide: a straight frictionless guide holding the domain at one end of a
// SlidingBeam2D (docs/theory.md §T-6.2):
//
//  - n·(r_j − o) = 0 at every node j of the guided domain, opening included;
//  - the opening is a section fixed in the guide frame, d·(r_k − o) = 0, which makes
//    the opening boundary X_k an unknown;
//  - optionally β + θ_k − α = 0 at the opening;
//  - the guide-opening term (T-26): the transverse reaction λ_k at the opening node is
//    a concentrated force F0 = −λ_k n at a variable boundary, so the X_k row gains
//    F0·½(J₋ ∂Ũ/∂ξ|₋ + J₊ ∂Ũ/∂ξ|₊) (= −½ λ_k J_out ∂ũ2/∂ξ|out for a guide along e1).
//    With it the guide's reaction is purely transverse (the paper's default); without
//    it the guide exerts the workless Eshelby-like axial force ≈ M²/(2EI) of a sleeve
//    whose edge reaction is normal to the bent beam. See docs/guide-opening.md.
//
// Topology events (docs/theory.md §T-14.4): when the beam has two domains, the one
// outside the guide is mortal. Retrieved below the beam's minDomainLength it vanishes:
// the whole beam is in the guide, every node gets a transverse row, the opening
// section's row becomes the tie X_k = X_end (the empty domain's boundaries coincide),
// and the end node is projected onto the guide's line. Pushed out, the end of a beam
// that is fully inside gives birth to the outside domain once it has passed the opening
// by birthLength: X_k is the material point at the opening, Ẋ_k the rate at which
// material passes it.
#pragma once
#include "constraints/boundary_reaction_term.h"
#include "constraints/point_on_frame.h"
#include "core/component.h"
#include "elements/beam_point.h"

namespace slidebeam {

class PrismaticGuide final : public Component {
 public:
  struct Options {
    bool openingTerm = true;
    bool fixRotation = false;
  };
  /// `domain` must be the first or last domain of a beam with at least two domains
  /// (InputError otherwise). `frame` gives the opening (origin) and direction (angle),
  /// the direction pointing out of the guide.
  PrismaticGuide(std::string name, SlidingBeam2D& beam, int domain, FrameSpec frame, Options opt, DofMap& dofs);
  std::string typeName() const override { return "prismaticGuide"; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  bool planTopology(const Eval& e) override;
  void adaptTopology(const Eval& e, DofMap& dofs, std::vector<std::string>& log) override;
  void transferState(State& s) const override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  WorkChannel workChannel() const override { return WorkChannel::Guide; }
  /// Throws InputError when the guided nodes do not lie on the guide's line at the
  /// start (a misaligned guide would pull the beam onto it), or, with fixRotation, when
  /// the beam's angle at the opening differs from the guide's.
  void checkInitial(const Eval& e) const override;
  void draw(const Eval& e, Drawing& d) const override;
  std::string multiplierLabel(int i) const override;

  bool reactionsAreConstraintForces() const override { return true; }
  /// Reaction columns lambda_axial, lambda_opening, normal_force, opening_term (below).
  std::vector<std::string> reactionFields() const override;
  double reaction(int id, const Eval& e, const double* residual) const override;
  /// Reactions for sensors: multiplier of the opening section [N] (axial), of the
  /// transverse row at the opening node [N], the sum of all transverse multipliers [N],
  /// and the opening term's generalized force on X_k [N] (0 when switched off).
  double lambdaAxial(const Eval& e) const { return e.z[outsideAlive() ? axial_.idx[8] : tie_[2]]; }
  double lambdaOpening(const Eval& e) const { return e.z[trans_[openingRow_].idx[8]]; }
  double normalForce(const Eval& e) const;
  double openingTermForce(const Eval& e) const;
  const Options& options() const { return opt_; }
  /// The domain outside the guide has elements (it may vanish and reappear, §T-14.4).
  bool outsideAlive() const { return beam_.alive(outside_); }

 private:
  // Multipliers switched on for the nodes of the guided domain (and the rotation row
  // while the opening is a section of the beam).
  void activateRows(DofMap& dofs) const;
  // d·(r − o) of the material point X at e [m]: > 0 outside the guide.
  double axialPosition(const Eval& e, double X) const;
  SlidingBeam2D& beam_;
  int domain_, outside_, k_, openingNode_, openingRow_ = 0;
  FrameSpec frame_;
  Options opt_;
  std::vector<int> nodes_;
  MultId mult0_ = -1;
  std::vector<PointOnFrame> trans_;
  PointOnFrame axial_, rot_;
  std::vector<BlockId> transBlocks_;
  BlockId axialBlock_, rotBlock_;
  BoundaryReactionTerm term_;
  std::array<int, 3> tie_{};  // X_k, X_end, λ of the tie while the outside is empty
  BlockId tieBlock_;
  mutable bool project_ = false;
  int stateSize_ = 0;  // the outside just vanished: put the end node on the line
};

}  // namespace slidebeam
