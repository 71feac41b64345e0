// Concentrated dead force (F1, F2 [N], global) and moment M [N m] on a beam at fixed ξ.
// On a sliding beam the material point under a fixed ξ changes with the boundaries: the
// load's virtual work is F·(δŨ(ξ) − U' δX(ξ)) (docs/theory.md §T-5.2, (T-21)), so the domain
// boundary rows gain +F·Ū' ∂X(ξ)/∂X_k, with Ū' the average of the one-sided gradients.
#pragma once
#include "elements/beam_point.h"
#include "elements/loads/load.h"

namespace slidebeam {

class PointLoad final : public Load {
 public:
  PointLoad(std::string name, const Beam2D& beam, double xi, std::array<double, 3> value, TimeFunctionPtr scale);
  std::string typeName() const override { return "pointLoad"; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;

 private:
  const Beam2D& beam_;
  double xi_;
  double F_[3];
  BeamPoint P_;
  BlockId block_;
};

/// Constant generalized forces on a list of coordinates (point masses, rigid bodies,
/// beam nodes of a material beam): r[i] −= value_i · factor.
class NodalLoad final : public Load {
 public:
  NodalLoad(std::string name, std::vector<CoordId> coords, std::vector<double> values, TimeFunctionPtr scale);
  std::string typeName() const override { return "nodalLoad"; }
  void bind(const DofMap& dofs, SparseAssembler&) override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval&, const JacobianCoefficients&, SparseAssembler&) const override {}

 private:
  std::vector<CoordId> coords_;
  std::vector<double> values_;
  std::vector<int> idx_;
};

}  // namespace slidebeam
