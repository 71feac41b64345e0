// TimeIntegrator on the linear oscillator m ẍ + k x = 0 (a PointMass2D on two ground
// springs, tests/extension/): second-order accuracy of the trapezoidal rule and of
// generalized-α, the spectral radius at infinity equal to ρ∞, and the trapezoidal
// rule's exact energy conservation on a linear system.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include "elements/forces/spring_damper.h"
#include "elements/point_mass2d.h"
#include "model/model.h"
#include "solvers/time_integrator.h"
#include "tests/extension/ground_spring.h"

namespace slidebeam {
namespace {

using extension::GroundSpring;

class OscillatorTest : public ::testing::Test {
 protected:
  // m = 1 kg, k = ω² on x and y; released from x = 1 m at rest.
  void build(double omega) {
    mass_ = &m_.add<PointMass2D>("m", 1.0, 1.0, 0.0);
    m_.add<GroundSpring>("sx", mass_->coord(0), omega * omega, 0.0);
    m_.add<GroundSpring>("sy", mass_->coord(1), omega * omega, 0.0);
    m_.finalize();
  }
  // x after n steps of h; also the largest energy drift |E − E0|/E0.
  double run(IntegratorOptions o, int n, double* drift = nullptr, std::vector<double>* history = nullptr) {
    System& sys = m_.system();
    TimeIntegrator ti(sys, o);
    State s = sys.makeState(0.0);
    ti.initialize(s);
    const int ix = sys.dofs().index(mass_->coord(0));
    auto energy = [&] {
      const ElementEnergy e = sys.energy(s.eval());
      return e.kinetic + e.strain;
    };
    const double e0 = energy();
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      ti.step(s);
      if (history) history->push_back(s.z[ix]);
      worst = std::max(worst, std::abs(energy() - e0) / e0);
    }
    if (drift) *drift = worst;
    return s.z[ix];
  }
  static IntegratorOptions options(IntegratorOptions::Scheme scheme, double h, double rhoInf = 0.9) {
    IntegratorOptions o;
    o.scheme = scheme;
    o.dt = h;
    o.rhoInf = rhoInf;
    o.newton.rtol = o.newton.atol = 1e-14;
    // The fits below read the scheme's recurrence from 12 steps, which needs every step
    // solved to round-off: the residual test (T-57) accepts at a tenth of the tolerance,
    // which the cube-root sensitivity of the triple root at ωh → ∞ shows (0.36 for 0.3).
    o.newton.residualTest = false;
    return o;
  }
  Model m_;
  PointMass2D* mass_ = nullptr;
};

TEST_F(OscillatorTest, BothSchemesAreSecondOrderAccurate) {
  build(2 * M_PI);  // period 1 s
  for (auto scheme : {IntegratorOptions::Scheme::Trapezoidal, IntegratorOptions::Scheme::GeneralizedAlpha}) {
    double err[3];
    for (int r = 0; r < 3; ++r) {
      // To t = 1.25 s, where x = cos(2πt) crosses zero: the phase error shows at first
      // order there (at a peak it would show squared, as h⁴).
      const int n = 50 << r;
      err[r] = std::abs(run(options(scheme, 1.25 / n), n) - std::cos(2 * M_PI * 1.25));
    }
    const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
    EXPECT_NEAR(p1, 2.0, 0.1) << "scheme " << static_cast<int>(scheme);
    EXPECT_NEAR(p2, 2.0, 0.05) << "scheme " << static_cast<int>(scheme);
  }
}

// The spectral radius of one step's amplification matrix A on a linear oscillator: x_n
// obeys the recurrence of A's characteristic polynomial, x_{n+m} = Σ c_j x_{n+j}, whose
// coefficients a least-squares fit over the history recovers; the radius is the largest
// root's modulus. m = 3 for generalized-α (x, v and the pseudo-acceleration); m = 2 for
// the trapezoidal rule, whose acceleration carries no memory (α_m = α_f = 0), so that a
// third coefficient would be undetermined.
double spectralRadius(const std::vector<double>& x, int m) {
  const int rows = static_cast<int>(x.size()) - m;
  Eigen::MatrixXd M(rows, m);
  Eigen::VectorXd y(rows);
  for (int n = 0; n < rows; ++n) {
    for (int j = 0; j < m; ++j) M(n, j) = x[n + m - 1 - j];
    y[n] = x[n + m];
  }
  const Eigen::VectorXd c = M.colPivHouseholderQr().solve(y);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(m, m);
  companion.row(0) = c.transpose();
  for (int j = 1; j < m; ++j) companion(j, j - 1) = 1;
  return companion.eigenvalues().cwiseAbs().maxCoeff();
}

TEST_F(OscillatorTest, GeneralizedAlphaDampsTheHighFrequencyLimitByRhoInf) {
  // ωh = 1e7: the limit ωh → ∞ up to O(1/(ωh)²) = 1e-14 in A, which splits the triple
  // root by its cube root, 2e-5 (at ωh = 1e4 the split is already 2e-3).
  build(1e7);
  for (double rho : {0.0, 0.3, 0.6, 0.9}) {
    std::vector<double> x;
    run(options(IntegratorOptions::Scheme::GeneralizedAlpha, 1.0, rho), 12, nullptr, &x);
    // At the limit −ρ∞ is a triple root (Arnold & Brüls 2007; Chung & Hulbert's α_m, α_f),
    // which the fit resolves to about ε^(1/3).
    EXPECT_NEAR(spectralRadius(x, 3), rho, 1e-4) << "rhoInf " << rho;
  }
}

TEST_F(OscillatorTest, TrapezoidalRuleDoesNotDamp) {
  // Its amplification factors are e^{±iθ}, θ = 2 atan(ωh/2), of modulus 1 at every ωh.
  // At ωh = 10 the two roots are well apart (at ωh → ∞ they merge at −1 and the fit
  // loses half the digits).
  build(10.0);
  std::vector<double> x;
  run(options(IntegratorOptions::Scheme::Trapezoidal, 1.0), 12, nullptr, &x);
  EXPECT_NEAR(spectralRadius(x, 2), 1.0, 1e-9);
}

TEST_F(OscillatorTest, TrapezoidalRuleConservesEnergyOnALinearSystem) {
  build(2 * M_PI);
  double drift = 0;
  run(options(IntegratorOptions::Scheme::Trapezoidal, 0.05), 2000, &drift);
  EXPECT_LT(drift, 1e-12);
  run(options(IntegratorOptions::Scheme::GeneralizedAlpha, 0.05, 0.5), 200, &drift);
  EXPECT_GT(drift, 1e-4) << "generalized-α with ρ∞ < 1 dissipates: the check can fail";
}

// A point mass whirling on a stiff spring to ground (geometrically nonlinear: the
// spring's direction turns): with Newton allowed few iterations, its steps halve.
class HalvedSteps : public ::testing::Test {
 protected:
  void SetUp() override {
    auto& mass = m.add<PointMass2D>("m", 1.0, 1.0, 0.0);
    Attachment a;
    a.coords = {mass.coord(0), mass.coord(1), -1, -1, -1};
    a.G[0][0] = a.G[1][1] = 1;
    m.add<SpringDamper>("s", MarkerSpec::ground(0, 0, 0), MarkerSpec::on(a, 0, 0, 0), 400.0, 0.0, 0.5);
    m.finalize();
    vy = m.system().dofs().index(mass.coord(1));
  }
  /// The start state, whirling and stretching the spring, initialized for ti.
  State start(TimeIntegrator& ti) {
    State s = m.system().makeState(0.0);
    s.zd[vy] = 12.0;
    ti.initialize(s);
    return s;
  }
  Model m;
  int vy = -1;  // the index of the mass's y coordinate
};

// A step halving inserts states inside a nominal step; the integrator reports each of them
// once, in order, to the sub-step observer (the energy account integrates work over
// them, docs/theory.md §T-9), and never the nominal step's end. With 3 Newton iterations
// every step halves, most of them more than once.
TEST_F(HalvedSteps, EverySubstepIsReportedOnceAndInOrder) {
  IntegratorOptions o;
  o.dt = 0.1;
  o.maxHalvings = 10;
  o.newton.maxIterations = 3;
  TimeIntegrator ti(m.system(), o);
  std::vector<double> inside;
  ti.setSubstepObserver([&](const State& x) { inside.push_back(x.t); });
  State s = start(ti);
  std::size_t seen = 0;
  for (int n = 1; n <= 40; ++n) {
    const double t0 = s.t;
    ti.step(s);
    for (; seen < inside.size(); ++seen) {
      EXPECT_GT(inside[seen], seen ? std::max(t0, inside[seen - 1]) : t0) << "step " << n;
      EXPECT_LT(inside[seen], s.t - 1e-12) << "step " << n;
    }
  }
  std::printf("[table] whirling mass, dt = 0.1 s, 3 Newton iterations: %ld halvings in 40 steps\n",
              ti.stats().halvings);
  // Each halving splits one interval in two: one new point inside.
  EXPECT_GT(ti.stats().halvings, 0) << "the case must halve to test anything";
  EXPECT_EQ(static_cast<long>(inside.size()), ti.stats().halvings);
}

// A step that fails leaves the state and its pseudo-accelerations as they were: the
// halved step then retries from them, and is the two half steps taken on their own.
TEST_F(HalvedSteps, AHalvedStepIsTheTwoHalfStepsFromTheSameStart) {
  const auto run = [&](double dt, int halvings, int steps, long& halved) {
    IntegratorOptions o;
    o.dt = dt;
    o.maxHalvings = halvings;
    o.newton.maxIterations = 5;
    TimeIntegrator ti(m.system(), o);
    State s = start(ti);
    for (int n = 0; n < steps; ++n) ti.step(s);
    halved = ti.stats().halvings;
    return s;
  };
  long halved = 0, none = 0;
  const State whole = run(0.05, 1, 1, halved);
  const State halves = run(0.025, 0, 2, none);
  ASSERT_EQ(halved, 1) << "the case must halve its step once to test anything";
  EXPECT_EQ(none, 0);
  for (int i = 0; i < whole.z.size(); ++i) {
    EXPECT_EQ(whole.z[i], halves.z[i]) << i;
    EXPECT_EQ(whole.zd[i], halves.zd[i]) << i;
  }
}

}  // namespace
}  // namespace slidebeam
