// BeamGE2D: the conventional geometrically exact (Simo–Vu-Quoc / Reissner) planar beam
// with two-node linear elements (docs/theory.md §T-1). Nodes may lie anywhere in the
// plane: each element's reference angle β comes from its nodes, so straight, inclined,
// polygonal and circular-arc beams are possible. Displacements are global; θ is the
// rotation from the reference configuration.
#pragma once
#include <array>
#include <vector>

#include "core/chain_layout.h"
#include "elements/beam2d.h"
#include "elements/beam_kernels.h"

namespace slidebeam {

class BeamGE2D final : public Beam2D {
 public:
  /// `points`: reference node positions [m] (at least two, no coincident neighbours;
  /// InputError otherwise). ξ is the arc length along the polygon.
  BeamGE2D(std::string name, const BeamSection& section, const std::vector<std::array<double, 2>>& points,
           DofMap& dofs);

  /// Node positions of a straight (sweep = 0) or circular-arc mesh of n elements from
  /// `start` to `end`; the arc subtends `sweep` [rad], counter-clockwise if positive.
  static std::vector<std::array<double, 2>> mesh(std::array<double, 2> start, std::array<double, 2> end, int n,
                                                 double sweep);

  std::string typeName() const override { return "beam"; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void addResidual(const Eval& e, double* r) const override;
  bool addResidualScale(const Eval& e, double* scale) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  ElementEnergy energy(const Eval& e) const override;

  double materialCoordinate(double xi, const Eval&) const override { return xi; }
  Stretch stretch(int) const override { return {}; }
  std::array<double, 2> position(double xi, double u1, double u2, const Eval&) const override;
  double elementAngle(int e) const override { return beta_[e]; }
  std::array<double, 2> referencePosition(int node) const { return ref_[node]; }
  /// Node at xi: p = reference + (u1, u2), α = β_e + θ (the angle of an adjacent element).
  Attachment attachmentAt(double xi) const override;

 private:
  // r += the element residuals, or their magnitudes (addResidualScale).
  void assembleResidual(const Eval& e, double* r, bool magnitudes) const;
  std::vector<std::array<double, 2>> ref_;
  std::vector<double> beta_, cb_, sb_;
  std::vector<BlockId> blocks_;
  std::vector<std::array<int, 6>> elemIdx_;  // element e: node a's then node b's (u1, u2, θ) indices
  ChainLayout<6> chain_;                     // elemIdx_ classified for the residual loop
  double irho_[3];
  mutable std::vector<double> buffer_;  // per-element results of the parallel loops
};

namespace kernels {

/// Residual of one BeamGE2D element: consistent mass (exact 2-point Gauss) times
/// accelerations plus internal forces; q = (u1, u2, θ) at nodes a and b.
/// D: double, or Pack4 with the data of four elements (lane i = element e0 + i).
template <class S, class D>
void geResidual(const BeamSection& p, D h, D beta, D cb, D sb, const double* irho, const S* q, const S* qdd, S* r) {
  const D m[4] = {h / 3.0, h / 6.0, h / 6.0, h / 3.0};
  kronAdd(m, irho, 1.0, qdd, r);
  S f[6], W, lW;
  internalForces(p, h, beta, cb, sb, q, S(1.0), f, W, lW);
  for (int i = 0; i < 6; ++i) r[i] += f[i];
}

}  // namespace kernels
}  // namespace slidebeam
