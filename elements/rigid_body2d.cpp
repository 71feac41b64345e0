#include "elements/rigid_body2d.h"

#include "elements/loads/point_load.h"

#include <cmath>

#include "core/errors.h"
#include "core/state.h"
#include "output/drawing.h"

namespace slidebeam {

RigidBody2D::RigidBody2D(std::string name, double mass, double inertia, std::array<double, 3> q0, Shape shape,
                         DofMap& dofs)
    : Component(std::move(name)), m_(mass), J_(inertia), q0_(q0), shape_(std::move(shape)) {
  const std::string who = "rigidBody '" + this->name() + "'";
  if (!(mass > 0) || !std::isfinite(mass)) throw InputError(who + ": mass must be positive");
  if (!(inertia > 0) || !std::isfinite(inertia)) throw InputError(who + ": inertia must be positive");
  c0_ = dofs.addCoordinates(3, this);
}

void RigidBody2D::bind(const DofMap& dofs, SparseAssembler& pattern) {
  for (int c = 0; c < 3; ++c) idx_[c] = dofs.index(c0_ + c);
  block_ = pattern.addBlock(idx_);
}

void RigidBody2D::initialize(State& s) const {
  for (int c = 0; c < 3; ++c) {
    s.z[idx_[c]] = q0_[c];
    s.zd[idx_[c]] = v0_[c];
  }
}

// Newton–Euler about the centre of mass: m ẍ, m ÿ, J φ̈ (no gyroscopic term in the plane).
void RigidBody2D::addResidual(const Eval& e, double* r) const {
  r[idx_[0]] += m_ * e.zdd[idx_[0]];
  r[idx_[1]] += m_ * e.zdd[idx_[1]];
  r[idx_[2]] += J_ * e.zdd[idx_[2]];
}

void RigidBody2D::addJacobian(const Eval&, const JacobianCoefficients& c, SparseAssembler& J) const {
  const double Je[9] = {c.m * m_, 0, 0, 0, c.m * m_, 0, 0, 0, c.m * J_};
  J.add(block_, Je);
}

ElementEnergy RigidBody2D::energy(const Eval& e) const {
  const double vx = e.zd[idx_[0]], vy = e.zd[idx_[1]], w = e.zd[idx_[2]];
  return {0.5 * m_ * (vx * vx + vy * vy) + 0.5 * J_ * w * w, 0.0};
}

Momentum RigidBody2D::momentum(const Eval& e) const {
  const double x = e.z[idx_[0]], y = e.z[idx_[1]], vx = e.zd[idx_[0]], vy = e.zd[idx_[1]], w = e.zd[idx_[2]];
  return {m_ * vx, m_ * vy, m_ * (x * vy - y * vx) + J_ * w};
}

void RigidBody2D::draw(const Eval& e, Drawing& d) const {
  const double x = e.z[idx_[0]], y = e.z[idx_[1]], phi = e.z[idx_[2]], c = std::cos(phi), s = std::sin(phi);
  std::vector<std::array<double, 2>> local;
  if (shape_.kind == Shape::Kind::Box) {
    const double a = shape_.w / 2, b = shape_.h / 2;
    local = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
  } else if (shape_.kind == Shape::Kind::Circle) {
    for (int k = 0; k < 24; ++k)
      local.push_back({shape_.r * std::cos(k * M_PI / 12), shape_.r * std::sin(k * M_PI / 12)});
  } else {
    local = shape_.points;
  }
  std::vector<int> pts;
  for (const auto& p : local) pts.push_back(d.addPoint(x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]));
  d.addCell(Drawing::CellType::Polygon, pts);
  Drawing::Array* a = d.cellArray("orientation", 1);
  Drawing::set(a, d.numCells() - 1, {phi});
}

std::string RigidBody2D::coordinateLabel(int i) const {
  static const char* n[3] = {"x", "y", "phi"};
  return "rigidBody '" + name() + "' " + n[i % 3];
}

Attachment RigidBody2D::attachmentAt(double) const {
  Attachment a;
  for (int c = 0; c < 3; ++c) a.coords[c] = coord(c);
  a.G[0][0] = a.G[1][1] = 1.0;
  a.g[2] = 1.0;
  a.label = typeName() + " '" + name() + "'";
  return a;
}

std::unique_ptr<Component> RigidBody2D::weight(const std::string& name, std::array<double, 2> g,
                                               std::shared_ptr<const TimeFunction> scale) const {
  return std::make_unique<NodalLoad>(name, std::vector<CoordId>{coord(0), coord(1)},
                                     std::vector<double>{m_ * g[0], m_ * g[1]}, scale);
}

}  // namespace slidebeam
