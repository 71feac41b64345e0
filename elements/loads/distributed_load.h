// Dead load per unit reference length, (f1 [N/m], f2 [N/m], m [N m/m]) in the global
// frame, on a whole beam or on a range of domains of a SlidingBeam2D.
//
// On a sliding beam its potential is W_ext = Σ_e (l/l0) ∫ f·Ũ dξ (docs/theory.md (T-15), §T-5.1),
// which depends on the boundaries through l. When the load covers only some domains, the
// boundaries of that range move relative to the material; the load must not do work by
// moving, so the range's ends get the terms r_{X_end} += f·Ũ(ξ_end), r_{X_start} −= f·Ũ(ξ_start)
// that cancel the Leibniz part of δW (T-20). Over the whole beam they cancel pairwise.
#pragma once
#include <array>

#include "elements/beam2d.h"
#include "elements/loads/load.h"

namespace slidebeam {

class DistributedLoad final : public Load {
 public:
  /// Acts on elements [firstElement, lastElement] of `beam`; the value is global.
  DistributedLoad(std::string name, const Beam2D& beam, int firstElement, int lastElement, std::array<double, 3> value,
                  TimeFunctionPtr scale);
  std::string typeName() const override { return "distributedLoad"; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;

 private:
  struct EndTerm {
    int iX = -1;      ///< unified index of the boundary coordinate
    int node[3];      ///< unified indices of the boundary node
    double sign = 0;  ///< +1 at the range end, −1 at its start
    BlockId block;
  };
  struct Elem {
    std::array<int, 8> idx;  ///< (q(6), X_{i+1}, X_i)
    double half;             ///< h/2
    double inv_l0;           ///< 1/l0
  };
  const Beam2D& beam_;
  std::vector<Elem> elems_;  ///< the stretched elements (their load depends on Q_e)
  /// The material elements' load, constant nodal forces (h/2) f summed per coordinate:
  /// r[fixedIdx_[i]] −= s · fixedForce_[i].
  std::vector<int> fixedIdx_;
  std::vector<double> fixedForce_;
  int e0_, e1_;
  double f_[3];  ///< beam-frame value
  std::vector<BlockId> blocks_;
  std::vector<EndTerm> ends_;
};

}  // namespace slidebeam
