// Cantilever under a dead tip load against the Reissner elastica (shooting), for
// PL²/EI = 1, 2, 10, with second-order convergence in the element count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/support/elastica.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

struct TipError {
  double e;  // max over u1, u2, θ of |FE − reference|
};

double tipError(double k, int n, const test::ElasticaTip& ref) {
  const auto c =
      test::runModel("models/benchmarks/cantilever_tip_load.xml", {{"k", std::to_string(k)}, {"n", std::to_string(n)}});
  EXPECT_EQ(c.size(), 1u) << "a static run writes one row";
  return std::max({std::abs(c.col("tip.u1")[0] - ref.u1), std::abs(c.col("tip.u2")[0] - ref.u2),
                   std::abs(c.col("tip.theta")[0] - ref.theta)});
}

TEST(Cantilever, ElasticaReferenceReproducesClassicalValues) {
  // Nearly inextensible: the classical values of Bisshopp & Drucker (1945) for PL²/EI = 1.
  const auto r = test::shootElastica(1, 1e12, 1e12, 1, 0, -1);
  EXPECT_NEAR(r.u2, -0.30172, 2e-5);
  EXPECT_NEAR(r.u1, -0.05643, 2e-5);
}

class CantileverLoad : public ::testing::TestWithParam<double> {};

TEST_P(CantileverLoad, ConvergesQuadraticallyToTheElastica) {
  const double k = GetParam();
  const auto ref = test::shootElastica(1, 1e4, 1e4, 1, 0, -k);
  std::vector<double> err;
  for (int n : {8, 16, 32, 64}) err.push_back(tipError(k, n, ref));
  std::printf(
      "[table] cantilever PL2/EI=%g ref u1=%.8f u2=%.8f theta=%.8f | max tip error n=8,16,32,64: %.3e %.3e %.3e %.3e\n",
      k, ref.u1, ref.u2, ref.theta, err[0], err[1], err[2], err[3]);
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    EXPECT_GT(order, 1.8) << "k=" << k << " refinement " << i;
    EXPECT_LT(order, 2.3) << "k=" << k << " refinement " << i;
  }
  // At n = 64 the error is the second-order discretization error (docs/validation.md).
  EXPECT_LT(err.back(), 3e-4 * std::max(1.0, k / 2));
}

INSTANTIATE_TEST_SUITE_P(Loads, CantileverLoad, ::testing::Values(1.0, 2.0, 10.0));

TEST(CantileverSuddenGravity, ConservesEnergyAndConvergesAtSecondOrderInTime) {
  // models/benchmarks/cantilever_sudden_gravity.xml (issue 15) to t = 0.5 s: with ρ∞ = 1
  // nothing is dissipated, so the work of gravity equals kinetic plus strain energy, and
  // the tip converges at second order when the step is halved.
  std::vector<double> tip;
  for (const char* dt : {"5e-4", "2.5e-4", "1.25e-4"}) {
    const auto c = test::runModel("models/benchmarks/cantilever_sudden_gravity.xml", {{"tEnd", "0.5"}, {"dt", dt}});
    const auto balance = c.col("energy.balance"), work = c.col("energy.work_load");
    double worst = 0;
    for (double b : balance) worst = std::max(worst, std::abs(b));
    // Measured 1.3e-7 J of 89 J at dt = 5e-4: Newton's tolerance per step, not the scheme.
    EXPECT_LT(worst, 1e-7 * work.back()) << "dt " << dt;
    tip.push_back(c.col("tip.u2").back());
  }
  const double e1 = std::abs(tip[0] - tip[1]), e2 = std::abs(tip[1] - tip[2]);
  std::printf("[table] cantilever sudden gravity tip u2(0.5 s) = %.9f m; step halvings change it by %.2e, %.2e\n",
              tip[2], e1, e2);
  EXPECT_GT(e1 / e2, 3.0) << "second order: 4";
  EXPECT_LT(e1, 1e-6);
}

}  // namespace
}  // namespace slidebeam
