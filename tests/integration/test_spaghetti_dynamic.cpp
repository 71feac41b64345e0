// Dynamic extended sliding spaghetti (docs/theory.md §T-11.2): retrieval into the guide,
// growing tip vibration, time-step convergence and the energy balance with and without
// the guide-opening term (§5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "output/energy_sensor.h"
#include "tests/support/cli_run.h"
#include "tests/support/model_run.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

const test::Csv& baseRun() {
  static const test::Csv c = test::runModel("models/paper/sliding_spaghetti.xml");
  return c;
}

// Zero crossings and spread of the tip's transverse acceleration over [a, b]: the slow
// swing of the beam has little acceleration, its vibration dominates.
struct Vib {
  int crossings;
  double amplitude;
};
Vib vibration(const test::Csv& c, double a, double b) {
  const auto t = c.col("t"), u = c.col("tip.u2");
  std::vector<double> acc;
  for (std::size_t i = 1; i + 1 < t.size(); ++i)
    if (t[i] >= a && t[i] <= b)
      acc.push_back((u[i + 1] - 2 * u[i] + u[i - 1]) / ((t[i + 1] - t[i]) * (t[i] - t[i - 1])));
  const double mean = std::accumulate(acc.begin(), acc.end(), 0.0) / acc.size();
  Vib v{0, 0};
  for (std::size_t i = 1; i < acc.size(); ++i) v.crossings += ((acc[i] - mean) * (acc[i - 1] - mean) < 0);
  for (double x : acc) v.amplitude = std::max(v.amplitude, std::abs(x - mean));
  return v;
}

TEST(SpaghettiDynamic, RunsToFourSecondsAndRetrievesTheBeam) {
  const auto& c = baseRun();
  const auto t = c.col("t"), X = c.col("opening.X"), s = c.col("retrieval.u1"), u2 = c.col("tip.u2");
  ASSERT_EQ(t.size(), 8001u);
  EXPECT_DOUBLE_EQ(t.back(), 4.0);
  EXPECT_NEAR(s.back(), -3.0, 1e-9);  // s(4) = -a0 T²/4 - 1 m/s · 2 s
  double dev = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    dev = std::max(dev, std::abs(X[i] - (X[0] - s[i])));
    if (t[i] < 1.0) {
      EXPECT_LT(u2[i], -1.5) << "the tip hangs below the guide axis at the start, t=" << t[i];
    }
  }
  // The opening's material point follows the retrieved length up to the axial stretch of
  // the pulled part (N/EA ≈ 1e-3 over 4 m).
  EXPECT_LT(dev, 5e-3);
  EXPECT_NEAR(c.col("outside.length").back(), 2.0, 5e-3);
}

TEST(SpaghettiDynamic, TipVibrationGrowsInFrequencyAndAmplitude) {
  const Vib first = vibration(baseRun(), 0.0, 1.0), last = vibration(baseRun(), 3.0, 4.0);
  std::printf(
      "[table] spaghetti tip acceleration: first second %d zero crossings (max %.3g m/s2), last second %d (max %.3g "
      "m/s2)\n",
      first.crossings, first.amplitude, last.crossings, last.amplitude);
  EXPECT_GT(last.crossings, first.crossings);
  EXPECT_GT(last.amplitude, 5 * first.amplitude);
}

TEST(SpaghettiDynamic, HalvingTheTimeStepChangesLittle) {
  const auto& c = baseRun();
  const auto f = test::runModel("models/paper/sliding_spaghetti.xml", {{"dt", "2.5e-4"}});
  const auto u1 = c.col("tip.u1"), u2 = c.col("tip.u2"), g1 = f.col("tip.u1"), g2 = f.col("tip.u2");
  ASSERT_EQ(f.size(), 2 * c.size() - 1);
  double d = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    d = std::max({d, std::abs(u1[i] - g1[2 * i]), std::abs(u2[i] - g2[2 * i])});
  std::printf("[table] spaghetti max tip difference dt=5e-4 vs 2.5e-4: %.3e m\n", d);
  // Measured 3.0e-6 m (session 14; 2.5e-6 m in session 13, 3.1e-6 m in session 12, 2.2e-6 m without the rule
  // (T-67), 3.2e-6 before issue 15): the trapezoidal rule is second order, so this difference is 3/4 of the
  // time-discretization error at dt = 5e-4, plus the iterates' own error of up to 8e-7 m (docs/validation.md).
  EXPECT_LT(d, 1e-5);
}

// The accepted iterates against a run at tol = 1e-13 (issue 15's criterion): the tip at
// t = 4 s within 1e-6 m. Newton's acceptance (T-57) and the shipped rent-or-buy rule
// (T-67) trade iterations for iterate error; this is what they may not give away.
TEST(SpaghettiDynamic, TheAcceptedIteratesMatchARunAtATightTolerance) {
  std::string xml = test::slurp(test::sourcePath("models/paper/sliding_spaghetti.xml"));
  const std::string dynamicEnd = "matrixCost=\"12\"/>";
  const auto at = xml.find(dynamicEnd);
  ASSERT_NE(at, std::string::npos) << "the shipped <dynamic> line changed";
  xml.replace(at, dynamicEnd.size(), "matrixCost=\"12\" tol=\"1e-13\"/>");
  Scene tight = test::sceneFromText(xml);
  const auto& c = baseRun();
  const auto f = test::runLoaded(tight);
  ASSERT_EQ(f.size(), c.size());
  const auto u1 = c.col("tip.u1"), u2 = c.col("tip.u2"), g1 = f.col("tip.u1"), g2 = f.col("tip.u2");
  double history = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    history = std::max({history, std::abs(u1[i] - g1[i]), std::abs(u2[i] - g2[i])});
  const double atEnd = std::max(std::abs(u1.back() - g1.back()), std::abs(u2.back() - g2.back()));
  std::printf("[table] spaghetti tip vs tol = 1e-13: %.3e m at t = 4 s, %.3e m over the run\n", atEnd, history);
  // Measured 1.4e-7 m at 4 s and 3.8e-7 m over the run (session 14, the convergence test of
  // (T-57a)); 5.7e-8 m and 7.6e-7 m in session 13 (session 12: 6.4e-8 and
  // 8.4e-7 m; 1.7e-7 m over the run without
  // (T-67); two runs at tol = 1e-13 by different binaries differ by 1.7e-7 m over the run:
  // the errors of single steps are amplified ~10⁴ on their way, docs/performance.md).
  EXPECT_LT(atEnd, 1e-6);
}

struct Balance {
  double error, scale, wTip, wGuide;
};

Balance energyBalance(const char* term) {
  Scene sc = test::loadModel("models/paper/sliding_spaghetti.xml", {{"opening_term", term}});
  sc.model.addSensor<EnergySensor>("energy");
  const auto c = test::runLoaded(sc);
  const auto b = c.col("energy.balance"), wt = c.col("energy.work_support"), wg = c.col("energy.work_guide");
  Balance r{0, 0, wt.back(), wg.back()};
  for (std::size_t i = 0; i < b.size(); ++i) {
    r.error = std::max(r.error, std::abs(b[i]));
    r.scale = std::max(r.scale, std::abs(wt[i]) + std::abs(wg[i]));
  }
  return r;
}

TEST(SpaghettiDynamic, EnergyBalanceCloses) {
  const Balance with = energyBalance("1"), without = energyBalance("0");
  std::printf(
      "[table] spaghetti energy: term=1 W_tip=%.2f J W_guide=%.2f J max|balance|/scale=%.2e; term=0 W_tip=%.2f J "
      "max|balance|/scale=%.2e\n",
      with.wTip, with.wGuide, with.error / with.scale, without.wTip, without.error / without.scale);
  // E(t) − E(0) = W_tip + W_guide (+ the weight's work) with the term; W_guide ≈ 760 J.
  EXPECT_LT(with.error / with.scale, 1e-5);
  EXPECT_NEAR(with.wGuide, 760.0, 30.0);
  // Without it the guide's Eshelby-like force is workless: E(t) − E(0) = W_tip.
  EXPECT_LT(without.error / without.scale, 1e-5);
  EXPECT_NEAR(without.wGuide, 0.0, 1e-6);
}

}  // namespace
}  // namespace slidebeam
