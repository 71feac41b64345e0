// The axial rod with three variable domains (docs/theory.md §T-11.1): SBF against GEBT on
// equal reference nodes, the displacement at the spatially fixed sections against the
// exact solution, and the energy balance, which fails when one transport term is lost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "elements/sliding_beam2d.h"
#include "tests/support/axial_rod_exact.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

using test::maxDiff;

TEST(AxialRodSbf, AgreesWithGebtAndTheDifferenceShrinksUnderRefinement) {
  std::vector<double> diff;
  for (int n : {16, 64, 256}) {
    const auto s = test::runModel("models/paper/axial_rod_sbf.xml", {{"n", std::to_string(n)}});
    const auto g = test::runModel("models/paper/axial_rod_gebt.xml", {{"n", std::to_string(n)}});
    ASSERT_EQ(s.size(), g.size());
    diff.push_back(maxDiff(s.col("tip.u1"), g.col("tip.u1")));
  }
  std::printf("[table] axial rod max |u_SBF - u_GEBT| at the tip, n=16,64,256: %.3e %.3e %.3e\n", diff[0], diff[1],
              diff[2]);
  EXPECT_LT(diff[1], diff[0]);
  EXPECT_LT(diff[2], diff[1]);
  // The independent prototype of docs/theory.md §T-11.1 finds 4.3e-4 (n = 64), 1.6e-4 (256).
  EXPECT_LT(diff[1], 6e-4);
  EXPECT_LT(diff[2], 2.5e-4);
}

TEST(AxialRodSbf, FineMeshesStartUnderTheSuddenLoadWithoutHalving) {
  // Issue 15: at n ≥ 8192 the first step diverged, because the predictor extrapolated the
  // start-up acceleration of the tip node (∝ n) over the step (docs/theory.md §T-8.6).
  // The first 40 steps at n = 16384 must now run with no halving and agree with GEBT on
  // the same mesh, as at every coarser n.
  auto run = [](const char* model) {
    Scene sc = test::loadModel(model, {{"n", "16384"}, {"tEnd", "0.04"}});
    const RunResult r = sc.model.run();
    EXPECT_TRUE(r.ok()) << model << ": " << r.reason;
    EXPECT_EQ(r.counters.halvings, 0) << model;
    return r.sensors.column("tip.u1");
  };
  const auto s = run("models/paper/axial_rod_sbf.xml"), g = run("models/paper/axial_rod_gebt.xml");
  ASSERT_EQ(s.size(), g.size());
  const double d = maxDiff(s, g), tip = std::abs(g.back());
  std::printf("[table] axial rod n=16384 to t=0.04: max |u_SBF - u_GEBT| at the tip %.3e (tip moved %.3e m)\n", d, tip);
  // Measured 1.8e-8 m of 1e-2 m: before the waves reach the sections the formulations
  // differ only by Newton's tolerance per step; 1e-6 m is 1e-4 of the tip motion.
  EXPECT_LT(d, 1e-6);
}

TEST(AxialRodSbf, SpatiallyFixedSectionsFollowTheExactSolution) {
  const auto c = test::runModel("models/paper/axial_rod_sbf.xml", {{"n", "256"}});
  const auto t = c.col("t");
  test::AxialRod exact;
  const std::pair<const char*, double> sections[] = {{"x1", 1.0}, {"x2", 1.5}};
  for (const auto& [name, x] : sections) {
    const auto u = c.col(std::string(name) + ".u1"), X = c.col(std::string(name) + ".X");
    double emax = 0, e2 = 0, kin = 0;
    for (std::size_t i = 0; i < t.size(); i += 4) {
      const double e = u[i] - exact.uAtPosition(x, t[i]);
      emax = std::max(emax, std::abs(e));
      e2 += e * e;
      // The material point at the section: X + ũ1 = x exactly (the constraint).
      kin = std::max(kin, std::abs(X[i] + u[i] - x));
    }
    const double rms = std::sqrt(e2 / (t.size() / 4));
    std::printf("[table] axial rod SBF n=256 section %s (x=%g): max error %.3e, rms %.3e\n", name, x, emax, rms);
    EXPECT_LT(kin, 1e-10);
    // Same discretization-error level as the tip of the GEBT rod (max 1e-3, rms 1e-4).
    EXPECT_LT(emax, 1.5e-3);
    EXPECT_LT(rms, 2e-4);
  }
}

double energyDrift(unsigned omit) {
  Scene sc = test::loadModel("models/paper/axial_rod_sbf.xml", {{"n", "64"}});
  dynamic_cast<SlidingBeam2D&>(*sc.model.system().find("rod")).setOmittedTerms(omit);
  const auto c = test::runLoaded(sc);
  const auto bal = c.col("energy.balance"), work = c.col("energy.work_load");
  double e = 0, scale = 0;
  for (std::size_t i = 0; i < bal.size(); ++i) {
    e = std::max(e, std::abs(bal[i]));
    scale = std::max(scale, std::abs(work[i]));
  }
  return e / scale;
}

TEST(AxialRodSbf, EnergyIsConservedAndATransportTermIsEssential) {
  const double full = energyDrift(0), noStretch = energyDrift(kOmitStretchRate);
  std::printf("[table] axial rod SBF n=64 relative energy drift: full %.2e, without (l'/l0) M q' %.2e\n", full,
              noStretch);
  // The trapezoidal rule is not exactly conservative for the (nonlinear) moving mesh:
  // the drift is second order in dt, about 1e-5 here (docs/theory.md §T-11.1).
  EXPECT_LT(full, 1e-4);
  EXPECT_GT(noStretch, 100 * full);
  EXPECT_GT(noStretch, 1e-3);
}

}  // namespace
}  // namespace slidebeam
