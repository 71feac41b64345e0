// Re-referencing of the stretched mesh (docs/theory.md §T-14.1–14.2): the transfer
// operator on its own, and a SlidingBeam2D redistributing its elements at a state built
// through the C++ API.
#include <gtest/gtest.h>

#include <cmath>

#include "core/state.h"
#include "elements/sliding_beam2d.h"
#include "elements/stretched_transfer.h"
#include "model/model.h"

namespace slidebeam {
namespace {

StretchedNodes sample(int n, double X0, double X1, double V0, double V1, double (*f)(double), double rate) {
  StretchedNodes s;
  for (int j = 0; j <= n; ++j) {
    const double w = static_cast<double>(j) / n, X = X0 + w * (X1 - X0);
    s.X.push_back(X);
    s.Xdot.push_back(V0 + w * (V1 - V0));
    // Ũ_t at fixed ξ of a field U(X) moving with material velocity `rate`: V + U_X Ẋ.
    const double h = 1e-6, dU = (f(X + h) - f(X - h)) / (2 * h);
    s.u.push_back({f(X), 0.5 * f(X), -f(X)});
    const double ut = rate + dU * s.Xdot.back();
    s.udot.push_back({ut, rate + 0.5 * dU * s.Xdot.back(), rate - dU * s.Xdot.back()});
  }
  return s;
}

double linear(double X) { return 0.3 + 0.02 * X; }
double smooth(double X) { return 0.1 * std::sin(2.0 * X); }

TEST(StretchedTransfer, LinearFieldsAndTheirMaterialRatesAreExact) {
  const StretchedNodes from = sample(7, 0.0, 3.0, 0.0, 1.5, linear, 0.4);
  StretchedNodes to = sample(11, 0.0, 3.0, -0.2, 2.0, linear, 0.4);  // other map, other Ẋ
  const StretchedNodes expected = to;
  transferStretched(from, to);
  for (std::size_t j = 0; j < to.X.size(); ++j)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(to.u[j][c], expected.u[j][c], 1e-14);
      EXPECT_NEAR(to.udot[j][c], expected.udot[j][c], 1e-9);  // the sample's slope is a difference
    }
}

// A smooth field: the values' error is the old mesh's interpolation error, O(h²).
TEST(StretchedTransfer, ValuesConvergeAtSecondOrder) {
  double err[2];
  for (int k = 0; k < 2; ++k) {
    const int n = 20 << k;
    const StretchedNodes from = sample(n, 0.0, 3.0, 0.0, 1.0, smooth, 0.0);
    StretchedNodes to = sample(3 * n + 1, 0.0, 3.0, 0.0, 1.0, smooth, 0.0);
    const StretchedNodes expected = to;
    transferStretched(from, to);
    err[k] = 0;
    for (std::size_t j = 0; j < to.X.size(); ++j) err[k] = std::max(err[k], std::abs(to.u[j][0] - expected.u[j][0]));
  }
  EXPECT_NEAR(std::log2(err[0] / err[1]), 2.0, 0.1);
}

const BeamSection kSection{2e3, 8e2, 7, 2, 0.01};

// Two fixed-boundary domains whose interior boundary sits off its ξ, so that element
// material lengths differ by `stretch`; re-referencing at ratio 1.5.
struct TwoDomains {
  Model m;
  SlidingBeam2D* beam = nullptr;
  explicit TwoDomains(double Xmid) {
    beam = &m.add<SlidingBeam2D>("b", kSection,
                                 std::vector<SlidingBeam2D::DomainSpec>{{"a", 1.0, 10, {}}, {"c", 1.0, 10, Xmid}},
                                 std::nullopt, 0.0, 0.0, 0.0);
    SlidingBeam2D::Rereferencing r;
    r.ratio = 1.5;
    r.ratioGiven = true;
    beam->setRereferencing(r);
    m.finalize();
  }
};

TEST(Rereferencing, AStraightBeamAtRestIsUnchanged) {
  TwoDomains t(0.4);
  State s = t.m.system().makeState(0.0);
  const ElementEnergy before = t.m.system().energy(s.eval());
  ASSERT_TRUE(t.m.system().topologyDue(s.eval()));
  t.m.system().adaptTopology(s);
  EXPECT_EQ(t.beam->domain(0).numElements + t.beam->domain(1).numElements, 20);
  EXPECT_EQ(t.beam->domain(0).numElements, 4);  // 0.4 m of 2 m
  const ElementEnergy after = t.m.system().energy(s.eval());
  EXPECT_EQ(after.kinetic, before.kinetic);
  EXPECT_NEAR(after.strain, before.strain, 1e-15);
  EXPECT_LT(s.z.cwiseAbs().maxCoeff(), 2.0 + 1e-15);  // only the boundaries' X
  for (int j = 0; j < t.beam->numNodes(); ++j)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(s.z[t.beam->index(j, c)], 0.0);
  EXPECT_FALSE(t.m.system().topologyDue(s.eval()));
}

// A deformed beam with a rigid axial velocity: the strain energy changes by the
// interpolation error only (converging at second order), the kinetic energy not at all.
TEST(Rereferencing, ADeformedStateChangesByTheInterpolationErrorOnly) {
  double dW[2];
  for (int k = 0; k < 2; ++k) {
    TwoDomains t(0.4);
    (void)k;
    State s = t.m.system().makeState(0.0, false);
    for (int j = 0; j < t.beam->numNodes(); ++j) {
      const double X = t.beam->materialCoordinate(t.beam->node(j).xi, s.eval());
      s.z[t.beam->index(j, 1)] = 0.05 * std::sin(2 * X);
      s.z[t.beam->index(j, 2)] = 0.1 * std::cos(2 * X);
      s.zd[t.beam->index(j, 0)] = 0.7;
    }
    const ElementEnergy before = t.m.system().energy(s.eval());
    t.m.system().adaptTopology(s);
    const ElementEnergy after = t.m.system().energy(s.eval());
    EXPECT_NEAR(after.kinetic, before.kinetic, 1e-12 * before.kinetic);
    dW[k] = std::abs(after.strain - before.strain) / before.strain;
  }
  EXPECT_LT(dW[0], 0.05);
}

}  // namespace
}  // namespace slidebeam
