#include "elements/beam2d.h"

#include "elements/loads/distributed_load.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/expression.h"
#include "core/state.h"
#include "elements/beam_kernels.h"
#include "output/drawing.h"

namespace slidebeam {

Beam2D::Beam2D(std::string name, const BeamSection& section) : Component(std::move(name)), section_(section) {}

void Beam2D::createNodes(DofMap& dofs, const std::vector<double>& xi) {
  require(nodes_.empty(), "Beam2D::createNodes called twice");
  require(xi.size() >= 2, "Beam2D: need at least two nodes");
  for (std::size_t i = 0; i < xi.size(); ++i) {
    // Reachable from input (a length of 1e308 makes the coordinates infinite; 1e-320 next
    // to 1 makes neighbours equal): an input error, not a programming one.
    if (!std::isfinite(xi[i]) || (i > 0 && !(xi[i] > xi[i - 1])))
      throw InputError(typeName() + " '" + this->name() + "': the material coordinates of its nodes must be finite " +
                       "and increase (node " + std::to_string(i) + ": xi = " + exactNumber(xi[i]) +
                       (i > 0 ? " after " + exactNumber(xi[i - 1]) : std::string()) +
                       "); a length far out of scale for double precision?");
    nodes_.push_back({xi[i], dofs.addCoordinates(3, this)});
  }
}

void Beam2D::bindNodes(const DofMap& dofs) {
  nodeIdx_.resize(3 * nodes_.size());
  for (std::size_t n = 0; n < nodes_.size(); ++n)
    for (int c = 0; c < 3; ++c) nodeIdx_[3 * n + c] = dofs.index(nodes_[n].coord + c);
}

int Beam2D::nodeAt(double xi) const {
  const double tol = 1e-9 * std::max(1.0, xiEnd() - xiBegin());
  auto it = std::lower_bound(nodes_.begin(), nodes_.end(), xi - tol, [](const Node& n, double x) { return n.xi < x; });
  if (it != nodes_.end() && std::abs(it->xi - xi) <= tol) return static_cast<int>(it - nodes_.begin());
  return -1;
}

int Beam2D::elementAt(double xi) const {
  require(xi >= xiBegin() - 1e-12 && xi <= xiEnd() + 1e-12, "Beam2D::elementAt: xi outside the beam");
  auto it = std::upper_bound(nodes_.begin(), nodes_.end(), xi, [](double x, const Node& n) { return x < n.xi; });
  int n = static_cast<int>(it - nodes_.begin()) - 1;  // last node with ξ_n <= xi
  n = std::clamp(n, 0, numNodes() - 2);
  // Nodes and elements are both ordered along ξ, so element n joins nodes n and n+1.
  return n;
}

Beam2D::Field Beam2D::field(double xi, const Eval& e) const {
  const int el = elementAt(xi);
  const Element& E = elements_[el];
  const double s = (xi - nodes_[E.a].xi) / E.h;
  double q[6];
  gather(el, e.z, q);
  Field f;
  f.u1 = (1 - s) * q[0] + s * q[3];
  f.u2 = (1 - s) * q[1] + s * q[4];
  f.theta = (1 - s) * q[2] + s * q[5];
  f.X = materialCoordinate(xi, e);
  const auto p = position(xi, f.u1, f.u2, e);
  f.x = p[0];
  f.y = p[1];
  return f;
}

double Beam2D::jacobianOf(int e, const Eval& ev) const {
  const Stretch st = stretch(e);
  if (st.ia < 0) return 1.0;
  return st.l0 / (ev.z[st.ia] - ev.z[st.ib]);
}

std::array<double, 3> Beam2D::sectionForces(int e, const Eval& ev) const {
  double q[6], out[3];
  gather(e, ev.z, q);
  const double beta = elementAngle(e);
  kernels::sectionForces(section_, elements_[e].h, beta, std::cos(beta), std::sin(beta), q, jacobianOf(e, ev), out);
  return {out[0], out[1], out[2]};
}

void Beam2D::addInitialField(int domain, int comp, std::shared_ptr<Expression> value,
                             std::shared_ptr<Expression> rate) {
  require(comp >= 0 && comp < 3, "Beam2D::addInitialField: component must be 0, 1 or 2");
  initial_.push_back({domain, comp, std::move(value), std::move(rate)});
}

void Beam2D::initialize(State& s) const {
  for (const InitialField& f : initial_) {
    for (const Element& el : elements_) {
      if (f.domain >= 0 && el.domain != f.domain) continue;
      for (int n : {el.a, el.b}) {
        const int i = index(n, f.comp);
        try {
          if (f.value) s.z[i] = f.value->at(nodes_[n].xi);
          if (f.rate) s.zd[i] = f.rate->at(nodes_[n].xi);
        } catch (const NumericalError& e) {  // the initial field is input: say whose it is
          throw InputError(typeName() + " '" + name() + "': initial field: " + e.what());
        }
      }
    }
  }
}

std::array<double, 3> Beam2D::materialVelocity(int e, double s, const Eval& ev) const {
  double qd[6];
  gather(e, ev.zd, qd);
  return {(1 - s) * qd[0] + s * qd[3], (1 - s) * qd[1] + s * qd[4], (1 - s) * qd[2] + s * qd[5]};
}

Momentum Beam2D::momentum(const Eval& ev) const {
  Momentum m;
  const double g = 0.5 / std::sqrt(3.0);
  double q[6];
  for (int e = 0; e < numElements(); ++e) {
    gather(e, ev.z, q);
    const Element& E = elements_[e];
    const double w = 0.5 * E.h * stretchFactor(e, ev);
    for (double s : {0.5 - g, 0.5 + g}) {
      const double xi = nodes_[E.a].xi + s * E.h;
      const auto v = materialVelocity(e, s, ev);
      const auto vg = toGlobal(v[0], v[1]);
      const auto r = position(xi, (1 - s) * q[0] + s * q[3], (1 - s) * q[1] + s * q[4], ev);
      m.px += w * section_.rhoA * vg[0];
      m.py += w * section_.rhoA * vg[1];
      m.L += w * (section_.rhoA * (r[0] * vg[1] - r[1] * vg[0]) + section_.rhoI * v[2]);
    }
  }
  return m;
}

std::string Beam2D::coordinateLabel(int i) const {
  static const char* names[3] = {"u1", "u2", "theta"};
  const int n = i / 3;
  std::ostringstream os;
  os << typeName() << " '" << name() << "' node " << n;
  if (n < numNodes()) os << " (xi=" << nodes_[n].xi << ")";
  os << " " << names[i % 3];
  return os.str();
}

void Beam2D::draw(const Eval& e, Drawing& d) const {
  std::vector<int> pt(nodes_.size());
  std::vector<std::array<double, 3>> nodal(nodes_.size(), {0, 0, 0}), cell(elements_.size());
  std::vector<int> count(nodes_.size(), 0);
  for (int el = 0; el < numElements(); ++el) {
    cell[el] = sectionForces(el, e);
    for (int n : {elements_[el].a, elements_[el].b}) {
      for (int k = 0; k < 3; ++k) nodal[n][k] += cell[el][k];
      ++count[n];
    }
  }
  using A = Drawing::Array;
  A *disp = d.pointArray("displacement", 3), *rot = d.pointArray("rotation", 1), *X = d.pointArray("X", 1),
    *xi = d.pointArray("xi", 1), *N = d.pointArray("N", 1), *Q = d.pointArray("Q", 1), *M = d.pointArray("M", 1);
  for (int n = 0; n < numNodes(); ++n) {
    const double u1 = e.z[index(n, 0)], u2 = e.z[index(n, 1)], th = e.z[index(n, 2)];
    const auto p = position(nodes_[n].xi, u1, u2, e);
    const auto ug = toGlobal(u1, u2);
    pt[n] = d.addPoint(p[0], p[1]);
    const double c = std::max(1, count[n]);
    Drawing::set(disp, pt[n], {ug[0], ug[1], 0.0});
    Drawing::set(rot, pt[n], {th});
    Drawing::set(X, pt[n], {materialCoordinate(nodes_[n].xi, e)});
    Drawing::set(xi, pt[n], {nodes_[n].xi});
    Drawing::set(N, pt[n], {nodal[n][0] / c});
    Drawing::set(Q, pt[n], {nodal[n][1] / c});
    Drawing::set(M, pt[n], {nodal[n][2] / c});
  }
  A *cN = d.cellArray("N", 1), *cQ = d.cellArray("Q", 1), *cM = d.cellArray("M", 1), *dom = d.cellArray("domain", 1);
  for (int el = 0; el < numElements(); ++el) {
    const int c = d.addCell(Drawing::CellType::Line, {pt[elements_[el].a], pt[elements_[el].b]});
    Drawing::set(cN, c, {cell[el][0]});
    Drawing::set(cQ, c, {cell[el][1]});
    Drawing::set(cM, c, {cell[el][2]});
    Drawing::set(dom, c, {static_cast<double>(elements_[el].domain)});
    drawCellData(el, c, d);
  }
}

std::unique_ptr<Component> Beam2D::weight(const std::string& name, std::array<double, 2> g,
                                          std::shared_ptr<const TimeFunction> scale) const {
  const double m = section_.rhoA;
  return std::make_unique<DistributedLoad>(name, *this, 0, numElements() - 1,
                                           std::array<double, 3>{m * g[0], m * g[1], 0.0}, scale);
}

}  // namespace slidebeam
