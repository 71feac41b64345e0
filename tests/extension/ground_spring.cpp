#include "tests/extension/ground_spring.h"

#include "core/errors.h"
#include "elements/point_mass2d.h"

namespace slidebeam::extension {

GroundSpring::GroundSpring(std::string name, CoordId coord, double k, double q0)
    : Component(std::move(name)), coord_(coord), k_(k), q0_(q0) {
  if (!(k >= 0)) throw InputError("groundSpring '" + this->name() + "': k must not be negative");
}

void GroundSpring::bind(const DofMap& dofs, SparseAssembler& pattern) {
  idx_ = dofs.index(coord_);
  const int ix[1] = {idx_};
  block_ = pattern.addBlock(ix);
}

void GroundSpring::addResidual(const Eval& e, double* r) const { r[idx_] += k_ * (e.z[idx_] - q0_); }

void GroundSpring::addJacobian(const Eval&, const JacobianCoefficients& c, SparseAssembler& J) const {
  const double Je[1] = {c.k * k_};
  J.add(block_, Je);
}

ElementEnergy GroundSpring::energy(const Eval& e) const {
  const double d = e.z[idx_] - q0_;
  return {0.0, 0.5 * k_ * d * d};
}

double GroundSpring::reaction(int, const Eval& e, const double*) const { return -k_ * (e.z[idx_] - q0_); }

void groundSpringTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  auto& m = b.ref<PointMass2D>(t, "mass", "pointMass");
  const int c = t.choice("coordinate", {"x", "y"}, "x") == "x" ? 0 : 1;
  b.model().add<GroundSpring>(name, m.coord(c), t.number("k"), m.initialPosition()[c]);
}

}  // namespace slidebeam::extension
