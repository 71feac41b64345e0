#include "elements/point_mass2d.h"

#include "elements/loads/point_load.h"

#include <cmath>

#include "core/errors.h"
#include "core/state.h"
#include "output/drawing.h"

namespace slidebeam {

PointMass2D::PointMass2D(std::string name, double mass, double x0, double y0, DofMap& dofs)
    : Component(std::move(name)), m_(mass), x0_(x0), y0_(y0) {
  if (!(mass > 0) || !std::isfinite(mass)) throw InputError("pointMass '" + this->name() + "': mass must be positive");
  c0_ = dofs.addCoordinates(2, this);
}

void PointMass2D::bind(const DofMap& dofs, SparseAssembler& pattern) {
  idx_[0] = dofs.index(c0_);
  idx_[1] = dofs.index(c0_ + 1);
  block_ = pattern.addBlock(idx_);
}

void PointMass2D::initialize(State& s) const {
  s.z[idx_[0]] = x0_;
  s.z[idx_[1]] = y0_;
}

void PointMass2D::addResidual(const Eval& e, double* r) const {
  for (int i : idx_) r[i] += m_ * e.zdd[i];
}

void PointMass2D::addJacobian(const Eval&, const JacobianCoefficients& c, SparseAssembler& J) const {
  const double Je[4] = {c.m * m_, 0, 0, c.m * m_};
  J.add(block_, Je);
}

ElementEnergy PointMass2D::energy(const Eval& e) const {
  return {0.5 * m_ * (e.zd[idx_[0]] * e.zd[idx_[0]] + e.zd[idx_[1]] * e.zd[idx_[1]]), 0.0};
}

Momentum PointMass2D::momentum(const Eval& e) const {
  const double x = e.z[idx_[0]], y = e.z[idx_[1]], vx = e.zd[idx_[0]], vy = e.zd[idx_[1]];
  return {m_ * vx, m_ * vy, m_ * (x * vy - y * vx)};
}

void PointMass2D::draw(const Eval& e, Drawing& d) const {
  const int p = d.addPoint(e.z[idx_[0]], e.z[idx_[1]]);
  d.addCell(Drawing::CellType::Vertex, {p});
}

std::string PointMass2D::coordinateLabel(int i) const { return "pointMass '" + name() + "' " + (i == 0 ? "x" : "y"); }

std::unique_ptr<Component> PointMass2D::weight(const std::string& name, std::array<double, 2> g,
                                               std::shared_ptr<const TimeFunction> scale) const {
  return std::make_unique<NodalLoad>(name, std::vector<CoordId>{coord(0), coord(1)},
                                     std::vector<double>{m_ * g[0], m_ * g[1]}, scale);
}

}  // namespace slidebeam
