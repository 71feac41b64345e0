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
  /// The stretched elements of one domain, summed: l/l0 is the same for all of them, so
  /// the residual is φ = (X_{i+1} − X_i)/l0 times constant nodal weights, and the
  /// boundary rows a dot product of those weights with the nodal coordinates.
  struct DomainLoad {
    int ia = -1, ib = -1;  ///< unified indices of X_{i+1}, X_i
    double inv_l0 = 0;     ///< 1/l0
    /// Loaded coordinates in runs of consecutive unified indices (a node's three, and
    /// neighbouring nodes'): first index, count; weight holds them all in that order.
    std::vector<std::array<int, 2>> runs;
    std::vector<double> weight;  ///< Σ over their elements of (h/2) f_c
  };
  const Beam2D& beam_;
  std::vector<Elem> elems_;          ///< the stretched elements (their load depends on Q_e), for the tangent
  std::vector<DomainLoad> domains_;  ///< the same elements by domain, for the residual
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
