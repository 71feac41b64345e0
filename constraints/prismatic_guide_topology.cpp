// Death and birth of the domain outside a PrismaticGuide (docs/theory.md §T-14.4).
#include <cmath>
#include <sstream>

#include "constraints/prismatic_guide.h"
#include "core/errors.h"
#include "core/state.h"

namespace slidebeam {

double PrismaticGuide::axialPosition(const Eval& e, double X) const {
  const auto f = beam_.field(beam_.xiOfMaterial(X, e), e);
  const auto [ox, oy, ang] = framePoseAt(frame_, e);
  return std::cos(ang) * (f.x - ox) + std::sin(ang) * (f.y - oy);
}

bool PrismaticGuide::planTopology(const Eval& e) {
  if (!beam_.mortal(outside_) || beam_.meshPinned()) return false;
  if (outsideAlive()) {
    if (beam_.domainLength(outside_, e) >= beam_.deathLength()) return false;
    beam_.requestDeath(outside_);
    project_ = true;
    return true;
  }
  const int end = outside_ == 0 ? 0 : beam_.numNodes() - 1, inward = outside_ == 0 ? 1 : -1;
  auto Xof = [&](int node) { return beam_.materialCoordinate(beam_.node(node).xi, e); };
  double sPrev = axialPosition(e, Xof(end));
  if (sPrev < beam_.birthLength()) return false;
  // The material point at the opening: d·(r − o) is linear in ξ within an element.
  for (int j = end + inward; j >= 0 && j < beam_.numNodes(); j += inward) {
    const double s = axialPosition(e, Xof(j));
    if (s > 0) {
      sPrev = s;
      continue;
    }
    const double Xa = Xof(j - inward), Xb = Xof(j), X = Xa + sPrev / (sPrev - s) * (Xb - Xa);
    // Ẋ_k: the material point X keeps d·(r − o) = 0, so Ẋ_k = −(∂g/∂t)|_X / (∂g/∂X),
    // with ∂g/∂t along the trajectory z + τ ż (docs/theory.md (T-63)).
    const double tau = 1e-6 * std::max(1.0, std::abs(e.t));
    auto along = [&](double sign) {
      const int n = stateSize_;
      Eigen::VectorXd z(n);
      for (int i = 0; i < n; ++i) z[i] = e.z[i] + sign * tau * e.zd[i];
      const Eval p{e.t + sign * tau, z.data(), e.zd, e.zdd, e.loadFactor};
      return axialPosition(p, X);
    };
    const double gX = (sPrev - s) / (Xa - Xb), gt = (along(1) - along(-1)) / (2 * tau);
    beam_.requestBirth(outside_, X, -gt / gX);
    return true;
  }
  throw NumericalError("prismaticGuide '" + name() + "': slidingBeam '" + beam_.name() +
                           "' has left the guide entirely (no material point inside)",
                       e.t);
}

void PrismaticGuide::adaptTopology(const Eval&, DofMap& dofs, std::vector<std::string>&) { activateRows(dofs); }

// After a death the nodes that were outside (their new places lie where the short
// outside domain was) come onto the guide's line, position and velocity, each by the
// smallest change of its (u1, u2): an inelastic arrest of the transverse motion that the
// guide now forbids (docs/theory.md (T-62)); its energy change is the event's.
void PrismaticGuide::transferState(State& s) const {
  if (!project_) return;
  project_ = false;
  constexpr int N = PointOnFrame::N - 1;
  const double tau = 1e-6 * std::max(1.0, std::abs(s.t));
  for (const PointOnFrame& p : trans_) {
    auto row = [&](double t, double& C, double* dC) {
      double x[N];
      for (int k = 0; k < N; ++k) x[k] = p.idx[k] >= 0 ? s.z[p.idx[k]] : 0.0;
      kernels::pointOnFrameRow(p, frame_, frame_.offsetAt(t), FrameRowKind::Transverse, x, C, dC);
    };
    double C, dC[N], Cp, Cm, unused[N];
    row(s.t, C, dC);
    const double g2 = dC[0] * dC[0] + dC[1] * dC[1];
    for (int c = 0; c < 2; ++c) s.z[p.idx[c]] -= C * dC[c] / g2;
    row(s.t, C, dC);
    row(s.t + tau, Cp, unused);
    row(s.t - tau, Cm, unused);
    double Cdot = (Cp - Cm) / (2 * tau);
    for (int k = 0; k < N; ++k)
      if (p.idx[k] >= 0) Cdot += dC[k] * s.zd[p.idx[k]];
    for (int c = 0; c < 2; ++c) s.zd[p.idx[c]] -= Cdot * dC[c] / g2;
  }
}

}  // namespace slidebeam
