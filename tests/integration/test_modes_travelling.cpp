// Modes of travelling spans (models/benchmarks/travelling_beam_modes.xml, docs/theory.md
// §T-12.2): the travelling string's closed-form frequencies and travelling-wave phase,
// the pinned-pinned travelling beam against a Galerkin expansion in sine modes (its
// gyroscopic coupling in closed form) at speeds up to and beyond the critical speed, the
// critical speeds themselves, and a time integration started in the first mode.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "elements/beam2d.h"
#include "solvers/linearization.h"
#include "solvers/time_integrator.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

using Complex = std::complex<double>;
const char* kModel = "models/benchmarks/travelling_beam_modes.xml";

// The same row selection as modes.csv: complex pairs by their member with Im λ > 0,
// real eigenvalues all; increasing |λ|, a divergence pair ±s ordered by its real part.
std::vector<Complex> rows(std::vector<Complex> l) {
  double scale = 0;
  for (auto x : l) scale = std::max(scale, std::abs(x));
  std::vector<Complex> r;
  for (auto x : l) {
    if (std::abs(x.imag()) <= 1e-9 * scale)
      r.push_back(x.real());
    else if (x.imag() > 0)
      r.push_back(x);
  }
  std::sort(r.begin(), r.end(), [](Complex a, Complex b) {
    const double d = std::abs(a) - std::abs(b);
    return std::abs(d) > 1e-6 * std::abs(b) ? d < 0 : a.real() < b.real();
  });
  return r;
}

// Galerkin reference for μ(w_tt + 2v w_xt + v² w_xx) − P w_xx + EI w_xxxx = 0, pinned at
// x = 0 and L, in φ_j = sin(jπx/L), j = 1..N:  M = μL/2 I,
// G_ij = 2μv ∫φ_i φ_j' dx = 2μv i j (1 − (−1)^{i+j})/(i² − j²) (i ≠ j),
// K_jj = ((P − μv²)(jπ/L)² + EI (jπ/L)⁴) L/2.
std::vector<Complex> galerkin(double v, double P, double EI, double mu, double L, int N) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(N, N) * (mu * L / 2), G = Eigen::MatrixXd::Zero(N, N),
                  K = Eigen::MatrixXd::Zero(N, N);
  for (int i = 1; i <= N; ++i) {
    const double k = i * M_PI / L;
    K(i - 1, i - 1) = ((P - mu * v * v) * k * k + EI * k * k * k * k) * L / 2;
    for (int j = 1; j <= N; ++j)
      if ((i + j) % 2 == 1) G(i - 1, j - 1) = 2 * mu * v * i * j * 2.0 / (i * i - j * j);
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * N, 2 * N);
  A.topRightCorner(N, N).setIdentity();
  A.bottomLeftCorner(N, N) = -M.inverse() * K;
  A.bottomRightCorner(N, N) = -M.inverse() * G;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  std::vector<Complex> l(es.eigenvalues().data(), es.eigenvalues().data() + 2 * N);
  return rows(l);
}

std::vector<Complex> modelRows(double v, double P, int n, double EI = 1, int modes = 6, double EA = 1e7) {
  const EigenResult r = test::modesOf(kModel, {{"v", test::formatNumber(v)},
                                               {"P", test::formatNumber(P)},
                                               {"EI", test::formatNumber(EI)},
                                               {"EA", test::formatNumber(EA)},
                                               {"n", std::to_string(n)},
                                               {"modes", std::to_string(modes)}});
  std::vector<Complex> l;
  for (const auto& m : r.modes) l.push_back(m.lambda);
  return rows(l);
}

class TravellingBeamModes : public ::testing::Test {};

TEST_F(TravellingBeamModes, GalerkinReferenceIsConverged) {
  for (double v : {0.0, 2.0, 3.6}) {
    const auto a = galerkin(v, 0, 1, 1, 1, 20), b = galerkin(v, 0, 1, 1, 1, 40);
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(a[k] - b[k]), 1e-6 * std::abs(b[2])) << "v " << v;
  }
}

// Frequencies against speed, P = 0 and P = 5, at 10 speeds each up to and beyond v_c.
TEST_F(TravellingBeamModes, FrequenciesAgainstSpeedMatchGalerkin) {
  for (double P : {0.0, 5.0}) {
    const double vc = std::sqrt(P + M_PI * M_PI);
    double err64 = 0, err128 = 0, errExtrapolated = 0;
    for (int i = 0; i < 10; ++i) {
      const double v = 1.2 * vc * i / 9;  // 0 .. 1.2 v_c
      const auto ref = galerkin(v, P, 1, 1, 1, 40);
      const auto a = modelRows(v, P, 64), b = modelRows(v, P, 128);
      for (int k = 0; k < 3; ++k) {
        const double scale = std::pow((k + 1) * M_PI, 2);  // the mode's frequency at rest
        err64 = std::max(err64, std::abs(a[k] - ref[k]) / scale);
        err128 = std::max(err128, std::abs(b[k] - ref[k]) / scale);
        errExtrapolated = std::max(errExtrapolated, std::abs((4.0 * b[k] - a[k]) / 3.0 - ref[k]) / scale);
      }
      std::printf("[table] travelling beam P=%g v=%.4f: lambda_1..3 model(128) %s, Galerkin %s\n", P, v,
                  (std::to_string(b[0].real()) + "+" + std::to_string(b[0].imag()) + "i " +
                   std::to_string(b[1].imag()) + "i " + std::to_string(b[2].imag()) + "i")
                      .c_str(),
                  (std::to_string(ref[0].real()) + "+" + std::to_string(ref[0].imag()) + "i " +
                   std::to_string(ref[1].imag()) + "i " + std::to_string(ref[2].imag()) + "i")
                      .c_str());
    }
    std::printf(
        "[table] travelling beam P=%g: max |lambda - Galerkin|/omega_k(0), n = 64: %.2e, n = 128: %.2e, "
        "extrapolated: %.2e\n",
        P, err64, err128, errExtrapolated);
    EXPECT_GT(err64 / err128, 3.5) << "second-order convergence to the reference";
    // What remains is the section's distance from the Euler-Bernoulli limit, below 1e-4
    // by the model's design (EA = 1e7: r² = EI/EA = 1e-7, a Timoshenko correction (kr)²(1 + E/κG)/2 of 2e-5 at mode 3).
    EXPECT_LT(errExtrapolated, 1e-4);
  }
}

TEST_F(TravellingBeamModes, CriticalSpeedIsWhereTheFirstFrequencyVanishes) {
  for (double P : {0.0, 5.0}) {
    const double vc = std::sqrt(P + M_PI * M_PI);
    double lo = 0.9 * vc, hi = 1.1 * vc;  // stable at lo, divergent at hi
    auto divergent = [&](double v) {
      bool grows = false;
      for (Complex l : modelRows(v, P, 128, 1, 3)) grows = grows || l.real() > 1e-6;
      return grows;
    };
    ASSERT_FALSE(divergent(lo));
    ASSERT_TRUE(divergent(hi));
    for (int i = 0; i < 30; ++i) (divergent(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    std::printf("[table] travelling beam P=%g: critical speed %.6f (exact %.6f, rel. %.1e)\n", P, lo, vc, lo / vc - 1);
    // The mesh error of the lowest frequency (1e-4 at n = 128, shown above) moves v_c by
    // about as much relative.
    EXPECT_NEAR(lo / vc, 1.0, 2e-4);
  }
}

// The travelling string: EI → 0, ω_n = nπ (c² − v²)/(c L), c² = P/μ. EI = 1e-8: its
// bending correction grows with the wave number k = ω/(c − v) of the forward wave and is
// 1.5e-4 at v/c = 0.9, mode 3, with EI = 1e-6, 1.5e-6 with 1e-8. EA = 1e6 (EA/EI = 1e14:
// more loses digits to round-off in the element stiffness).
TEST_F(TravellingBeamModes, TravellingStringFrequencies) {
  const double P = 10, EA = 1e6, mu = 1 / (1 + P / EA), c = std::sqrt(P / mu);
  for (double ratio : {0.0, 0.3, 0.6, 0.9}) {
    const double v = ratio * c;
    const auto a = modelRows(v, P, 128, 1e-8, 3, EA), b = modelRows(v, P, 256, 1e-8, 3, EA);
    for (int k = 0; k < 3; ++k) {
      const double exact = (k + 1) * M_PI * (c * c - v * v) / c;
      const double e64 = std::abs(a[k] - Complex(0, exact)) / exact, e128 = std::abs(b[k] - Complex(0, exact)) / exact;
      std::printf(
          "[table] travelling string v/c=%.1f mode %d: exact %.6f, n=256 %.6f, rel. error n=128 %.1e n=256 %.1e\n",
          ratio, k + 1, exact, b[k].imag(), e64, e128);
      // Second order in the wave number of the stretched mesh, k h with k = ω/(c − v): the
      // error itself grows towards v = c; the extrapolated value must be exact.
      const double extrapolated = (4 * b[k].imag() - a[k].imag()) / 3;
      EXPECT_GT(e64 / e128, 3.5) << "second order";
      EXPECT_LT(std::abs(extrapolated / exact - 1), 2e-5);
    }
  }
}

// The eigenvector of a travelling string is e^{iβx} sin(nπx/L), β = nπv/(cL): the phase
// grows linearly along the span (a travelling-wave component).
TEST_F(TravellingBeamModes, TravellingStringModeHasTheTravellingWavePhase) {
  const double P = 10, EA = 1e6, mu = 1 / (1 + P / EA), c = std::sqrt(P / mu), v = 0.6 * c;
  Scene sc = test::loadModel(
      kModel, {{"v", test::formatNumber(v)}, {"P", "10"}, {"EI", "1e-8"}, {"EA", "1e6"}, {"n", "128"}, {"modes", "2"}});
  const EigenResult r = test::modesOf(sc);
  const auto& beam = dynamic_cast<const Beam2D&>(*sc.model.find("beam"));
  for (int k = 0; k < 2; ++k) {
    const double beta = (k + 1) * M_PI * v / c;
    const int ref = beam.nodeAt(0.5 / (k + 1));  // an antinode
    const Complex a0 = r.modes[k].shape[beam.index(ref, 1)];
    double worst = 0;
    for (int node = 1; node + 1 < beam.numNodes(); ++node) {
      const double x = beam.node(node).xi, x0 = beam.node(ref).xi;
      if (std::abs(std::sin((k + 1) * M_PI * x)) < 0.2) continue;  // near a node of sin the phase is ill-defined
      double d = std::arg(r.modes[k].shape[beam.index(node, 1)] / a0) - beta * (x - x0);
      d = std::remainder(d, M_PI);  // the sine changes sign: the phase is defined mod π
      worst = std::max(worst, std::abs(d));
    }
    std::printf("[table] travelling string v/c=0.6 mode %d: max phase deviation from beta x = %.2e rad\n", k + 1,
                worst);
    EXPECT_LT(worst, 1e-3);
  }
}

// A free oscillation started in the first mode of a travelling beam (v = 1.5, P = 0),
// integrated by the trapezoidal rule, oscillates at the computed frequency and keeps
// the computed (complex) shape Re(a φ e^{iωt}).
TEST_F(TravellingBeamModes, TimeIntegrationFollowsTheFirstMode) {
  std::vector<double> freqErr, shapeErr;
  for (int stepsPerPeriod : {100, 200}) {
    Scene sc = test::loadModel(kModel, {{"v", "1.5"}, {"n", "32"}, {"modes", "2"}});
    sc.model.finalize();
    System& sys = sc.model.system();
    State s0 = sys.makeState(0.0);
    solveInitialAccelerations(sys, s0, LinearSolverKind::Klu);
    EigenOptions eo;
    eo.modes = 1;
    eo.shift = -0.01;
    const EigenResult r = solveModes(linearize(sys, s0), eo);
    ASSERT_EQ(r.modes.size(), 1u);
    const Complex lam = r.modes[0].lambda;
    const double w = lam.imag(), T = 2 * M_PI / w, a = 1e-5;
    const Eigen::VectorXcd& phi = r.modes[0].shape;
    State s = s0;
    for (int i = 0; i < phi.size(); ++i) {
      s.z[i] += a * phi[i].real();
      s.zd[i] += a * (lam * phi[i]).real();
    }
    IntegratorOptions io;
    io.dt = T / stepsPerPeriod;
    io.newton.rtol = io.newton.atol = 1e-13;
    TimeIntegrator ti(sys, io);
    ti.initialize(s);
    const auto& beam = dynamic_cast<const Beam2D&>(*sc.model.find("beam"));
    const int probe = beam.index(beam.nodeAt(0.25), 1);
    std::vector<double> up;  // upward zero crossings of u2 at the quarter point
    double prev = s.z[probe] - s0.z[probe], worstShape = 0;
    const int steps = 3 * stepsPerPeriod;
    for (int j = 1; j <= steps; ++j) {
      ti.step(s);
      const double u = s.z[probe] - s0.z[probe];
      if (prev < 0 && u >= 0) up.push_back(s.t - io.dt * u / (u - prev));
      prev = u;
      if (j % (stepsPerPeriod / 4) == 0)  // compare the whole transverse field every quarter period
        for (int node = 0; node < beam.numNodes(); ++node) {
          const int i = beam.index(node, 1);
          if (i >= phi.size()) continue;  // a driven coordinate
          const double predicted = (a * phi[i] * std::exp(Complex(0, w * s.t))).real();
          worstShape = std::max(worstShape, std::abs(s.z[i] - s0.z[i] - predicted) / a);
        }
    }
    ASSERT_GE(up.size(), 2u);
    const double measured = 2 * M_PI * (up.size() - 1) / (up.back() - up.front());
    freqErr.push_back(std::abs(measured / w - 1));
    shapeErr.push_back(worstShape);
    std::printf("[table] time vs frequency domain, T/dt = %d: omega %.8f, measured %.8f (rel. %.1e), shape %.1e\n",
                stepsPerPeriod, w, measured, freqErr.back(), worstShape);
  }
  // The trapezoidal rule's period error is (ω dt)²/12: 3.3e-4 and 8.2e-5 here.
  EXPECT_LT(freqErr[1], 1.2e-4);
  EXPECT_GT(freqErr[0] / freqErr[1], 3.0);
  EXPECT_LT(shapeErr[1], 1e-2);
}

}  // namespace
}  // namespace slidebeam
