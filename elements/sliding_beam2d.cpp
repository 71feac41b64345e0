#include "elements/sliding_beam2d.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/autodiff.h"
#include "core/dual.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "core/state.h"
#include "output/drawing.h"

namespace slidebeam {

SlidingBeam2D::SlidingBeam2D(std::string name, const BeamSection& section, const std::vector<DomainSpec>& specs,
                             std::optional<double> endX0, double originX, double originY, double angle, DofMap& dofs)
    : Beam2D(std::move(name), section), ox_(originX), oy_(originY), cb_(std::cos(angle)), sb_(std::sin(angle)) {
  const std::string who = "slidingBeam '" + this->name() + "'";
  if (specs.empty()) throw InputError(who + ": needs at least one domain");
  irho_[0] = irho_[1] = section.rhoA;
  irho_[2] = section.rhoI;
  std::vector<int> counts;
  for (const DomainSpec& d : specs) {
    if (!(d.length > 0) || !std::isfinite(d.length))
      throw InputError(who + ": domain '" + d.name + "' length must be positive");
    if (d.elements < 0) throw InputError(who + ": domain '" + d.name + "' needs a non-negative element count");
    domains_.push_back({d.name, 0, 0, 0, 0});
    specXi_.push_back(d.length);
    counts.push_back(d.elements);
  }
  const int n = static_cast<int>(specs.size());
  mortal_.assign(n, false);
  for (int i = 0; i < n; ++i)
    if (counts[i] == 0 && ((i != 0 && i != n - 1) || n < 2))
      throw InputError(who + ": domain '" + specs[i].name +
                       "' has no elements; only an outer domain next to another may start empty "
                       "(docs/theory.md §T-14.4)");
  // Initial boundary values: an empty domain's boundaries coincide with its outer end.
  double x = 0;
  for (int i = 0; i < n; ++i) {
    X0_.push_back(specs[i].X0 ? *specs[i].X0 : x);
    x += specs[i].length;
  }
  X0_.push_back(endX0 ? *endX0 : x);
  if (counts.front() == 0) X0_[1] = X0_[0];
  if (counts.back() == 0) X0_[n - 1] = X0_[n];
  for (int k = 1; k <= n; ++k)
    if (!(X0_[k] > X0_[k - 1]) && counts[k - 1] > 0)
      throw InputError(who + ": initial boundary values X0 must increase (domain '" + domains_[k - 1].name +
                       "' would have non-positive material length)");
  std::vector<bool> live(n);
  for (int i = 0; i < n; ++i) live[i] = counts[i] > 0;
  if (std::none_of(live.begin(), live.end(), [](bool b) { return b; }))
    throw InputError(who + ": every domain is empty; at least one needs elements");
  createNodes(dofs, nodeXi(boundaryXiFor(live), counts));
  layOut(boundaryXiFor(live), counts);
  boundary0_ = dofs.addCoordinates(numBoundaries(), this);
  mode_.assign(numBoundaries(), BoundaryMode::Fixed);
  kinematic_.assign(numBoundaries(), nullptr);
  claimedBy_.assign(numBoundaries(), "");
  Xd0_.assign(numBoundaries(), std::nullopt);
  setRereferencing({});
}

int SlidingBeam2D::domainIndex(const std::string& n) const {
  for (int i = 0; i < numDomains(); ++i)
    if (domains_[i].name == n) return i;
  return -1;
}

std::string SlidingBeam2D::boundaryName(int k) const {
  if (k < numDomains()) return domains_[k].name + ".start";
  return domains_.back().name + ".end";
}

void SlidingBeam2D::setBoundaryKinematic(int k, TimeFunctionPtr p, const std::string& by) {
  require(k >= 0 && k < numBoundaries(), "setBoundaryKinematic: bad boundary");
  if (mode_[k] != BoundaryMode::Fixed)
    throw InputError(by + ": boundary " + boundaryName(k) + " of slidingBeam '" + name() +
                     "' is already determined by " + claimedBy_[k]);
  mode_[k] = BoundaryMode::Kinematic;
  kinematic_[k] = std::move(p);
  claimedBy_[k] = by;
}

void SlidingBeam2D::setBoundaryFree(int k, const std::string& by) {
  require(k >= 0 && k < numBoundaries(), "setBoundaryFree: bad boundary");
  if (k == 0 || k == numDomains())
    throw InputError(by + ": boundary " + boundaryName(k) + " is an outer boundary of slidingBeam '" + name() +
                     "'; an outer boundary must be a fixed material point or kinematically "
                     "prescribed, it cannot depend on the deformation (docs/theory.md §T-4)");
  if (mode_[k] != BoundaryMode::Fixed)
    throw InputError(by + ": boundary " + boundaryName(k) + " of slidingBeam '" + name() +
                     "' is already determined by " + claimedBy_[k]);
  mode_[k] = BoundaryMode::Free;
  claimedBy_[k] = by;
}

void SlidingBeam2D::prepare(DofMap& dofs) {
  for (int k = 0; k < numBoundaries(); ++k) {
    const std::string by = "slidingBeam '" + name() + "' boundary " + boundaryName(k);
    if (mode_[k] == BoundaryMode::Fixed) dofs.drive(boundaryCoord(k), std::make_shared<ConstantFunction>(X0_[k]), by);
    if (mode_[k] == BoundaryMode::Kinematic) dofs.drive(boundaryCoord(k), kinematic_[k], claimedBy_[k]);
    if (mode_[k] == BoundaryMode::Free && !Xd0_[k]) dofs.setRateFromConstraints(boundaryCoord(k));
  }
}

void SlidingBeam2D::bind(const DofMap& dofs, SparseAssembler& pattern) {
  bindNodes(dofs);
  // A prescription of a node other than the two ends refers to it by number (§T-14.1).
  for (int n = 1; n + 1 < numNodes(); ++n)
    for (int c = 0; c < 3; ++c)
      if (dofs.isDriven(coord(n, c)) && pins_.empty()) pinMesh("a prescription of node " + std::to_string(n));
  const bool thresholdsGiven = reref_.ratioGiven || reref_.minLength || reref_.birthLength;
  if (!pins_.empty() && thresholdsGiven && reref_.ratio > 0)
    throw InputError("slidingBeam '" + name() + "': its mesh cannot be re-referenced: " + pins_.front() +
                     " refers to an element or an interior node by number (docs/theory.md §T-14.1); remove the "
                     "re-referencing attributes or attach at a domain boundary or an end");
  boundaryIdx_.resize(numBoundaries());
  for (int k = 0; k < numBoundaries(); ++k) boundaryIdx_[k] = dofs.index(boundaryCoord(k));
  elemIdx_.resize(numElements());
  blocks_.resize(numElements());
  for (int e = 0; e < numElements(); ++e) {
    const Element& el = elements_[e];
    auto& ix = elemIdx_[e];
    for (int c = 0; c < 3; ++c) {
      ix[c] = index(el.a, c);
      ix[3 + c] = index(el.b, c);
    }
    ix[6] = boundaryIdx_[el.domain + 1];
    ix[7] = boundaryIdx_[el.domain];
    blocks_[e] = pattern.addBlock(ix);
  }
  chain_.build(elemIdx_);
}

void SlidingBeam2D::initialize(State& s) const {
  for (int k = 0; k < numBoundaries(); ++k) {
    s.z[boundaryIdx_[k]] = X0_[k];
    if (Xd0_[k]) s.zd[boundaryIdx_[k]] = *Xd0_[k];
  }
  Beam2D::initialize(s);
}

void SlidingBeam2D::addResidual(const Eval& ev, double* r) const { assembleResidual(ev, r, false); }

bool SlidingBeam2D::addResidualScale(const Eval& ev, double* scale) const {
  assembleResidual(ev, scale, true);
  return true;
}

void SlidingBeam2D::assembleResidual(const Eval& ev, double* r, bool magnitudes) const {
  forEachElement4(
      numElements(), 8, buffer_,
      [&](int e0, double* out) {  // four elements in the lanes of Pack4 (core/simd_pack.h)
        Pack4 Q[8], Qd[8], Qdd[8], re[8];
        const auto* ix = &elemIdx_[e0];
        chain_.gather(e0, ev.z, ix, Q);
        chain_.gather(e0, ev.zd, ix, Qd);
        chain_.gather(e0, ev.zdd, ix, Qdd);
        kernels::slidingResidual(consts4_[e0 / 4], section_, irho_, Q, Qd, Qdd, re, omit_);
        Pack4::toLanes(re, 8, out);  // lane-major: scatterGroup reads the Pack4s as they are
      },
      [&](int e, double* re) {
        double Q[8], Qd[8], Qdd[8];
        gather8(e, ev.z, Q);
        gather8(e, ev.zd, Qd);
        gather8(e, ev.zdd, Qdd);
        for (int i = 0; i < 8; ++i) re[i] = 0.0;
        kernels::slidingResidual(consts_[e], section_, irho_, Q, Qd, Qdd, re, omit_);
      },
      [&](int e0, const double* re) { chain_.scatterGroup(e0, &elemIdx_[e0], re, r, magnitudes); },
      [&](int e, const double* re) { chain_.scatter(e, elemIdx_[e], re, r, magnitudes); });
}

void SlidingBeam2D::addJacobian(const Eval& ev, const JacobianCoefficients& c, SparseAssembler& J) const {
  forEachElement(
      numElements(), 64, buffer_,
      [&](int e, double* Je) {
        double Q[8], Qd[8], Qdd[8];
        gather8(e, ev.z, Q);
        gather8(e, ev.zd, Qd);
        gather8(e, ev.zdd, Qdd);
        const auto& E = consts_[e];
        localJacobian<8, Dual<8>>(
            Q, Qd, Qdd, c,
            [&](const auto* q, const auto* qd, const auto* qdd, auto* r) {
              kernels::slidingResidual(E, section_, irho_, q, qd, qdd, r, omit_);
            },
            Je);
      },
      [&](int e, const double* Je) { J.add(blocks_[e], Je); });
}

ElementEnergy SlidingBeam2D::energy(const Eval& ev) const {
  ElementEnergy t;
  double Q[8], Qd[8];
  for (int e = 0; e < numElements(); ++e) {
    gather8(e, ev.z, Q);
    gather8(e, ev.zd, Qd);
    t.kinetic += kernels::slidingKinetic(consts_[e], irho_, Q, Qd);
    double f[6], W, lW;
    kernels::internalForces(section_, consts_[e].h, 0.0, 1.0, 0.0, Q, consts_[e].l0 / (Q[6] - Q[7]), f, W, lW);
    t.strain += W;
  }
  return t;
}

void SlidingBeam2D::checkState(const Eval& ev) const {
  for (int i = 0; i < numDomains(); ++i) {
    if (!alive(i)) continue;
    const double l = domainLength(i, ev), l0 = domains_[i].xi1 - domains_[i].xi0;
    // A mortal domain is removed before it degenerates (§T-14.3); only inversion is an error.
    const double floor = mortal_[i] ? 0.0 : collapseRatio_ * l0;
    if (!(l > floor)) {
      std::ostringstream os;
      os << "slidingBeam '" << name() << "': domain '" << domains_[i].name << "' "
         << (l <= 0 ? "inverted" : "collapsed") << ": material length " << l << " m";
      if (mortal_[i])
        os << " within one step; it vanishes below minDomainLength = " << deathLength_
           << " m, which must exceed the length the boundary travels in a step (docs/theory.md §T-14.3)";
      else
        os << " is below " << collapseRatio_ << " of its reference length " << l0
           << " m; the stretched-coordinate map is singular (docs/theory.md §T-4, last note)";
      throw NumericalError(os.str(), ev.t);
    }
  }
}

std::string SlidingBeam2D::coordinateLabel(int i) const {
  if (i < 3 * numNodes()) return Beam2D::coordinateLabel(i);
  const int k = i - 3 * numNodes();
  return "slidingBeam '" + name() + "' boundary X_" + std::to_string(k + 1) + " (" + boundaryName(k) + ")";
}

double SlidingBeam2D::materialCoordinate(double xi, const Eval& ev) const {
  int d = 0;
  while (d + 1 < numDomains() && (xi > domains_[d].xi1 || !alive(d))) ++d;
  const Domain& D = domains_[d];
  const double Xa = ev.z[boundaryIdx_[d]], Xb = ev.z[boundaryIdx_[d + 1]];
  return Xa + (xi - D.xi0) * (Xb - Xa) / (D.xi1 - D.xi0);
}

Beam2D::Stretch SlidingBeam2D::stretch(int e) const {
  const Domain& D = domains_[elements_[e].domain];
  return {elemIdx_[e][6], elemIdx_[e][7], D.xi1 - D.xi0, D.xi0, D.xi1};
}

// U̇ = ∂Ũ/∂t + (∂Ũ/∂ξ) ṽ with ṽ = [Ẋ_{i+1}(ξ_i − ξ) − Ẋ_i(ξ_{i+1} − ξ)]/l (T-9).
std::array<double, 3> SlidingBeam2D::materialVelocity(int e, double s, const Eval& ev) const {
  double Q[8], Qd[8];
  gather8(e, ev.z, Q);
  gather8(e, ev.zd, Qd);
  const Domain& D = domains_[elements_[e].domain];
  const double xi = nodes_[elements_[e].a].xi + s * elements_[e].h, l = Q[6] - Q[7];
  const double vt = (Qd[6] * (D.xi0 - xi) - Qd[7] * (D.xi1 - xi)) / l;
  std::array<double, 3> v;
  for (int c = 0; c < 3; ++c) v[c] = (1 - s) * Qd[c] + s * Qd[3 + c] + (Q[3 + c] - Q[c]) / elements_[e].h * vt;
  return v;
}

double SlidingBeam2D::stretchFactor(int e, const Eval& ev) const {
  return (ev.z[elemIdx_[e][6]] - ev.z[elemIdx_[e][7]]) / consts_[e].l0;
}

std::array<double, 2> SlidingBeam2D::position(double xi, double u1, double u2, const Eval& ev) const {
  const double X = materialCoordinate(xi, ev);
  const auto g = toGlobal(X + u1, u2);
  return {ox_ + g[0], oy_ + g[1]};
}

std::array<double, 2> SlidingBeam2D::toBeamFrame(double fx, double fy) const {
  return {cb_ * fx + sb_ * fy, -sb_ * fx + cb_ * fy};
}

std::array<double, 2> SlidingBeam2D::toGlobal(double u1, double u2) const {
  return {cb_ * u1 - sb_ * u2, sb_ * u1 + cb_ * u2};
}

Attachment SlidingBeam2D::attachmentAt(double xi) const {
  const int n = nodeAt(xi);
  if (n < 0) throw InputError(typeName() + " '" + name() + "': xi = " + std::to_string(xi) + " is not a node");
  if (n != 0 && n + 1 != numNodes()) pinMesh("a marker at node " + std::to_string(n));
  const int d = n == 0 ? 0 : element(n - 1).domain;
  const Domain& D = domains_[d];
  const double w = (node(n).xi - D.xi0) / (D.xi1 - D.xi0);
  Attachment a;
  for (int c = 0; c < 3; ++c) a.coords[c] = coord(n, c);
  a.coords[3] = boundaryCoord(d + 1);
  a.coords[4] = boundaryCoord(d);
  a.c[0] = ox_;
  a.c[1] = oy_;
  // ∂p/∂(u1, u2, θ, X_{i+1}, X_i) = R(β) [e1, e2, 0, w e1, (1 − w) e1]   (T-41)
  a.G[0][0] = cb_;
  a.G[0][1] = -sb_;
  a.G[1][0] = sb_;
  a.G[1][1] = cb_;
  a.G[0][3] = cb_ * w;
  a.G[1][3] = sb_ * w;
  a.G[0][4] = cb_ * (1.0 - w);
  a.G[1][4] = sb_ * (1.0 - w);
  a.a0 = std::atan2(sb_, cb_);
  a.g[2] = 1.0;
  // Forces at a node whose material point is an unknown would need the concentrated-
  // load term (docs/theory.md §T-5.3); joints and springs attach to material points only
  // (a fixed or kinematic boundary, or a node of a domain whose boundaries are).
  a.mustBeDriven[3] = w != 0.0;
  a.mustBeDriven[4] = w != 1.0;
  a.requirement =
      "a marker at a sliding-beam node whose material point is an unknown "
      "(a free domain boundary) is not supported; use a MovingSupport there";
  a.label = typeName() + " '" + name() + "' node " + std::to_string(n);
  return a;
}

}  // namespace slidebeam
