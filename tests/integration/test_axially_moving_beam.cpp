// Axially moving beam with a lifted support (docs/theory.md §T-11.3) against a second
// formulation at v0 = 0, the effect of the transport speed, and small vibrations of a
// travelling span against the classical travelling-string frequencies.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "elements/sliding_beam2d.h"
#include "output/reaction_sensor.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

using test::maxDiff;

TEST(AxiallyMovingBeam, AtRestAgreesWithAConventionalPrestrainedBeam) {
  // SBF with n per domain against BeamGE2D with 2n elements; both converge, together.
  std::vector<double> diff, sbfChange, gebtChange;
  std::vector<double> prevS, prevG;
  for (int n : {16, 32, 64}) {
    const auto s = test::runModel("models/paper/axially_moving_beam.xml",
                                  {{"v0", "0"}, {"n1", std::to_string(n)}, {"n2", std::to_string(n)}});
    const auto g = test::runModel("models/benchmarks/axially_moving_beam_gebt.xml", {{"n", std::to_string(2 * n)}});
    const auto us = s.col("mid.u2"), ug = g.col("mid.u2");
    ASSERT_EQ(us.size(), ug.size());
    diff.push_back(maxDiff(us, ug));
    if (!prevS.empty()) {
      sbfChange.push_back(maxDiff(us, prevS));
      gebtChange.push_back(maxDiff(ug, prevG));
    }
    prevS = us;
    prevG = ug;
  }
  std::printf("[table] moving beam v0=0 max |u2_SBF - u2_GEBT| (n per half 16,32,64): %.3e %.3e %.3e\n", diff[0],
              diff[1], diff[2]);
  std::printf("[table] moving beam v0=0 change under refinement SBF %.3e %.3e, GEBT %.3e %.3e\n", sbfChange[0],
              sbfChange[1], gebtChange[0], gebtChange[1]);
  EXPECT_LT(diff[2], diff[1]);
  EXPECT_LT(diff[1], diff[0]);
  EXPECT_LT(diff[2], 2e-3);  // of a 0.4 m lift
  EXPECT_LT(sbfChange[1], sbfChange[0]);
  EXPECT_LT(gebtChange[1], gebtChange[0]);
}

// Root mean square of the second differences of v over the samples with t > t0: a
// reaction that alternates from step to step has one of the size of the alternation.
double roughness(const std::vector<double>& t, const std::vector<double>& v, double t0) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 2; i < v.size(); ++i)
    if (t[i - 2] > t0) {
      const double d = v[i] - 2 * v[i - 1] + v[i - 2];
      s += d * d;
      ++n;
    }
  return std::sqrt(s / n);
}

TEST(AxiallyMovingBeam, LiftReactionAgreesWithAConventionalBeamAndDoesNotRing) {
  // The support's transverse reaction against the GEBT twin's reaction of its prescribed
  // lift. After t = T the lift's acceleration jumps to zero; a multiplier row rang there
  // under the trapezoidal rule (every step alternating by ±0.005 around 0.027 N at
  // n = 64); the eliminated row (docs/theory.md (T-24a)) does not.
  std::vector<double> diff, rough, roughGebt;
  for (int n : {16, 32, 64}) {
    const auto s = test::runModel("models/paper/axially_moving_beam.xml",
                                  {{"v0", "0"}, {"n1", std::to_string(n)}, {"n2", std::to_string(n)}});
    Scene g = test::loadModel("models/benchmarks/axially_moving_beam_gebt.xml", {{"n", std::to_string(2 * n)}});
    const Component& lift = *g.model.system().find("right_lift");
    g.model.addSensor<ReactionSensor>("lift", lift, std::vector<std::string>{"lambda"});
    const auto gc = test::runLoaded(g);
    const auto t = s.col("t"), ls = s.col("lift.lambda_transverse"), lg = gc.col("lift.lambda_u2");
    ASSERT_EQ(ls.size(), lg.size());
    diff.push_back(maxDiff(ls, lg));
    rough.push_back(roughness(t, ls, 1.1));
    roughGebt.push_back(roughness(t, lg, 1.1));
  }
  std::printf(
      "[table] moving beam v0=0 max |lambda_SBF - lambda_GEBT| of the lift (n per half 16,32,64): %.3e %.3e "
      "%.3e N\n",
      diff[0], diff[1], diff[2]);
  std::printf(
      "[table] moving beam v0=0 roughness of the lift reaction after T, SBF %.3e %.3e %.3e, GEBT %.3e %.3e "
      "%.3e N\n",
      rough[0], rough[1], rough[2], roughGebt[0], roughGebt[1], roughGebt[2]);
  for (int k = 0; k < 3; ++k) EXPECT_LT(rough[k], 2 * roughGebt[k]) << k;  // the ring was 400x at n = 64
  // First order in the element length (a shear force at the end of linear elements): the
  // difference halves with every refinement.
  EXPECT_LT(diff[1], 0.6 * diff[0]);
  EXPECT_LT(diff[2], 0.6 * diff[1]);
  EXPECT_LT(diff[2], 0.025);  // of a reaction of up to 0.36 N
}

TEST(AxiallyMovingBeam, MidSpanAmplitudeGrowsWithTheTransportSpeed) {
  std::vector<double> amp;
  for (const char* v : {"0", "0.1", "0.2"}) {
    const auto c = test::runModel("models/paper/axially_moving_beam.xml", {{"v0", v}});
    const auto t = c.col("t"), u2 = c.col("mid.u2");
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] > 1.5) {
        lo = std::min(lo, u2[i]);
        hi = std::max(hi, u2[i]);
      }
    amp.push_back(hi - lo);
  }
  std::printf("[table] moving beam peak-to-peak mid-span deflection after the lift, v0=0,0.1,0.2: %.4f %.4f %.4f m\n",
              amp[0], amp[1], amp[2]);
  EXPECT_GT(amp[1], amp[0]);
  EXPECT_GT(amp[2], amp[1]);
}

// ω of the best least-squares fit w(t) ≈ c0 + Σ_{k≤4} a_k cos kωt + b_k sin kωt (golden
// section on ω): the travelling string's modes are harmonics, so this uses all samples.
double fitFrequency(const std::vector<double>& t, const std::vector<double>& w, double guess) {
  auto residual = [&](double om) {
    Eigen::MatrixXd A(t.size(), 9);
    Eigen::VectorXd b(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      A(i, 0) = 1;
      for (int k = 1; k <= 4; ++k) {
        A(i, 2 * k - 1) = std::cos(k * om * t[i]);
        A(i, 2 * k) = std::sin(k * om * t[i]);
      }
      b[i] = w[i];
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
    return (A * x - b).squaredNorm();
  };
  double a = 0.9 * guess, b = 1.1 * guess;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 70; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    (residual(c) < residual(d) ? b : a) = (residual(c) < residual(d) ? d : c);
  }
  return 0.5 * (a + b);
}

double stringFrequencyError(double v0, int n, unsigned omit = 0) {
  Scene sc = test::loadModel("models/benchmarks/travelling_string.xml",
                             {{"v0", std::to_string(v0)}, {"n", std::to_string(n)}});
  dynamic_cast<SlidingBeam2D&>(*sc.model.system().find("beam")).setOmittedTerms(omit);
  const auto c = test::runLoaded(sc);
  const double EA = 100, eps0 = 0.1, rhoA = 1, D = 1;
  const double N = EA * eps0, mu = rhoA / (1 + eps0), cw = std::sqrt(N / mu), v = (1 + eps0) * v0;
  const double omega = M_PI / D * (cw * cw - v * v) / cw;
  return fitFrequency(c.col("t"), c.col("mid.u2"), omega) / omega - 1.0;
}

TEST(TravellingString, FrequenciesMatchTheClassicalResultUpToHalfTheWaveSpeed) {
  // c = 3.317 m/s; v0 = 1.5 m/s is v = 1.65 m/s ≈ c/2.
  for (double v0 : {0.0, 0.75, 1.5}) {
    std::vector<double> e;
    for (int n : {16, 32, 64}) e.push_back(stringFrequencyError(v0, n));
    std::printf("[table] travelling string v0=%.2f relative frequency error n=16,32,64 per domain: %.2e %.2e %.2e\n",
                v0, e[0], e[1], e[2]);
    EXPECT_LT(std::abs(e[1]), 1e-3) << "v0=" << v0;
    for (int k : {1, 2}) {  // h²: the error falls by about 4 per refinement
      const double ratio = e[k - 1] / e[k];
      EXPECT_GT(ratio, 3.3) << "v0=" << v0;
      EXPECT_LT(ratio, 4.7) << "v0=" << v0;
    }
  }
}

TEST(TravellingString, DroppingTheGyroscopicTermsWouldBeCaught) {
  const double full = stringFrequencyError(1.5, 32), ablated = stringFrequencyError(1.5, 32, kOmitCoriolis);
  std::printf("[table] travelling string v0=1.5: error %.2e with all terms, %.2e without (V-V^T), (W-W^T)\n", full,
              ablated);
  EXPECT_GT(std::abs(ablated), 1e-2);  // several percent
  EXPECT_GT(std::abs(ablated), 30 * std::abs(full));
}

}  // namespace
}  // namespace slidebeam
