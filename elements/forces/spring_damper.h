// A spring-damper between the points of two markers: axial force
//   f = k (ℓ − ℓ0) + c ℓ̇,   ℓ = |p2 − p1|,
// pulling the points together for f > 0 (residual r = f ∂ℓ/∂q, the gradient of ½k(ℓ−ℓ0)²
// plus the damping force). ℓ0 defaults to the initial distance.
#pragma once
#include <optional>

#include "core/component.h"
#include "core/marker.h"

namespace slidebeam {

class SpringDamper final : public Component {
 public:
  static constexpr int N = 10;  ///< marker 1 (5), marker 2 (5)
  /// k [N/m] ≥ 0, c [N s/m] ≥ 0 (InputError otherwise).
  SpringDamper(std::string name, MarkerSpec m1, MarkerSpec m2, double k, double c, std::optional<double> length0);
  std::string typeName() const override { return "springDamper"; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void initialize(State& s) const override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  ElementEnergy energy(const Eval& e) const override;
  WorkChannel workChannel() const override { return WorkChannel::Load; }
  void draw(const Eval& e, Drawing& d) const override;
  /// Reaction columns length [m] and force [N] (the spring part k (ℓ − ℓ0)).
  std::vector<std::string> reactionFields() const override;
  double reaction(int id, const Eval& e, const double* residual) const override;
  /// Current length ℓ [m] and force f [N].
  std::array<double, 2> lengthAndForce(const Eval& e) const;

 private:
  template <class S>
  void kernel(const S* q, const S* qd, double t, S* r) const;
  MarkerSpec m1_, m2_;
  double k_, c_;
  mutable std::optional<double> l0_;
  std::array<int, N> idx_{};
  BlockId block_;
};

}  // namespace slidebeam
