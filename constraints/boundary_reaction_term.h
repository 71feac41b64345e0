// The concentrated-load rule at a variable boundary (docs/theory.md §T-5.3, (T-22)) for a
// constraint reaction: a transverse reaction λ_k of a frame row at node ξ_k is the
// concentrated force F0 = −λ_k n on whatever material is at ξ_k, so the boundary rows
// gain F0·Ū' ∂X(ξ_k)/∂X with Ū' = ½(J₋ ∂Ũ/∂ξ|₋ + J₊ ∂Ũ/∂ξ|₊). With a guide this is the
// guide-opening term (T-26). n is the frame's normal; for a frame on a rigid body it
// turns with the body, n = n(φ_b), which makes the term depend on φ_b (docs/guide-opening.md).
#pragma once
#include "constraints/frame.h"
#include "core/sparse_assembler.h"
#include "elements/beam_point.h"
#include "elements/sliding_beam2d.h"

namespace slidebeam {

class BoundaryReactionTerm {
 public:
  /// Local layout: BeamPoint (16), λ_k, body φ.
  static constexpr int N = BeamPoint::N + 2;
  void bind(const SlidingBeam2D& beam, double xi, int multIndex, const FrameSpec& frame, SparseAssembler& pattern);
  void addResidual(const Eval& e, double* r) const;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const;
  /// The term's generalized force on the boundary rows [N] (sum of both slots).
  double force(const Eval& e) const;

 private:
  template <class S>
  void kernel(const S* loc, double t, S* r) const;
  void gather(const Eval& e, double* loc) const;
  BeamPoint P_;
  std::array<int, N> idx_{};
  double beta_ = 0;
  const FrameSpec* frame_ = nullptr;
  BlockId block_;
};

}  // namespace slidebeam
