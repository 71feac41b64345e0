// Static extended sliding spaghetti (docs/theory.md §T-11.2) against the paper's converged
// values, with and without the guide-opening term (§5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "output/vtk_reader.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

struct Result {
  double u1, u2, X, lambdaAxial;
};

Result solve(int n, int term, std::string* dir = nullptr) {
  const auto c = test::runModel(
      "models/paper/sliding_spaghetti_static.xml",
      {{"n_in", std::to_string(n / 6)}, {"n_out", std::to_string(5 * n / 6)}, {"opening_term", std::to_string(term)}},
      dir);
  EXPECT_EQ(c.size(), 1u);
  return {c.col("tip.u1")[0], c.col("tip.u2")[0], c.col("opening.X")[0], c.col("guide.lambda_axial")[0]};
}

const int kMeshes[] = {6, 12, 24, 48, 96, 192, 600};

TEST(SpaghettiStatic, ConvergesMonotonicallyToThePaperWithTheOpeningTerm) {
  const double r1 = -0.548784, r2 = -2.144722;
  double prev1 = 1e9, prev2 = 1e9, prevL = 1e9;
  for (int n : kMeshes) {
    const Result r = solve(n, 1);
    std::printf("[table] spaghetti static n=%d term=1: u1=%.6f u2=%.6f X2=%.8f lambda_axial=%.4f\n", n, r.u1, r.u2, r.X,
                r.lambdaAxial);
    const double e1 = r.u1 - r1, e2 = r.u2 - r2;
    EXPECT_LT(std::abs(e1), prev1) << n;  // monotone: errors shrink ...
    EXPECT_LT(std::abs(e2), prev2) << n;
    EXPECT_LT(e1, 2e-6) << n;  // ... from one side (below the limit)
    EXPECT_LT(e2, 2e-6) << n;
    // The guide's axial reaction vanishes under refinement: its reaction is transverse.
    EXPECT_LT(std::abs(r.lambdaAxial), prevL) << n;
    prev1 = std::abs(e1);
    prev2 = std::abs(e2);
    prevL = std::abs(r.lambdaAxial);
    // The material point at the opening moved slightly into the guide.
    EXPECT_LT(r.X, 1.0);
    EXPECT_GT(r.X, 0.9999);
  }
  EXPECT_LT(prev1, 2e-6);
  EXPECT_LT(prev2, 2e-6);
  EXPECT_LT(prevL, 0.05);
}

TEST(SpaghettiStatic, WithoutTheOpeningTermTheGuideExertsTheEshelbyForce) {
  for (int n : kMeshes) {
    const Result r = solve(n, 0);
    std::printf("[table] spaghetti static n=%d term=0: u1=%.6f u2=%.6f lambda_axial=%.4f\n", n, r.u1, r.u2,
                r.lambdaAxial);
    // ≈ M²/(2 EI) with M ≈ −2302 N m at the opening: 429 N on every mesh (≥ 24 elements).
    if (n >= 24) {
      EXPECT_NEAR(-r.lambdaAxial, 429.0, 2.0) << n;
    }
    if (n == 600) {
      EXPECT_NEAR(r.u1, -0.548704, 5e-6);
      EXPECT_NEAR(r.u2, -2.145017, 5e-6);
    }
  }
}

TEST(SpaghettiStatic, GuidedPartCarriesNoTransverseDisplacement) {
  std::string dir;
  solve(48, 1, &dir);
  const auto frames = readPvdFiles(dir + "/sliding_spaghetti_static.pvd");
  ASSERT_EQ(frames.size(), 1u);
  const VtuSummary v = readVtu(dir + "/" + frames[0]);
  const auto xi = v.pointArray("xi"), object = v.pointArray("object");
  ASSERT_FALSE(xi.empty());
  int guided = 0;
  for (std::size_t i = 0; i < xi.size(); ++i)
    if (object[i] == 0.0 && xi[i] <= 1.0 + 1e-12) {  // object 0: the beam
      EXPECT_NEAR(v.y[i], 0.0, 1e-12);
      ++guided;
    }
  EXPECT_EQ(guided, 48 / 6 + 1);
}

}  // namespace
}  // namespace slidebeam
