// KLU (default), UMFPACK and the bordered band give the same runs: static cantilever and the dynamic SBF
// axial rod with its modified-Newton matrix reuse across steps.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/model_run.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

test::Csv withSolver(const std::string& model, const std::string& tag, const std::string& solver, const Overrides& o) {
  std::ifstream f(test::sourcePath(model));
  std::string xml((std::istreambuf_iterator<char>(f)), {});
  const auto p = xml.find("<" + tag + " ");
  xml.insert(p + tag.size() + 2, "linearSolver=\"" + solver + "\" ");
  Scene sc = test::sceneFromText(xml, o);
  return test::runLoaded(sc);
}

TEST(LinearSolvers, UmfpackAgreesWithKlu) {
  const auto a = withSolver("models/benchmarks/cantilever_tip_load.xml", "static", "klu", {{"k", "10"}});
  const auto b = withSolver("models/benchmarks/cantilever_tip_load.xml", "static", "umfpack", {{"k", "10"}});
  EXPECT_NEAR(a.col("tip.u2")[0], b.col("tip.u2")[0], 1e-10);
  const auto c = withSolver("models/paper/axial_rod_sbf.xml", "dynamic", "klu", {{"n", "32"}});
  const auto d = withSolver("models/paper/axial_rod_sbf.xml", "dynamic", "umfpack", {{"n", "32"}});
  EXPECT_LT(test::maxDiff(c.col("tip.u1"), d.col("tip.u1")), 1e-8);
  EXPECT_LT(test::maxDiff(c.col("x1.X"), d.col("x1.X")), 1e-8);
}

TEST(LinearSolvers, BorderedBandAgreesWithKlu) {
  // The dynamic spaghetti's iteration matrix is a band of 9 + 9 with the opening's
  // boundary as border; both solvers must give the same run to the Newton tolerance.
  const auto a = withSolver("models/paper/sliding_spaghetti.xml", "dynamic", "klu", {{"tEnd", "0.5"}});
  const auto b = withSolver("models/paper/sliding_spaghetti.xml", "dynamic", "banded", {{"tEnd", "0.5"}});
  EXPECT_LT(test::maxDiff(a.col("tip.u1"), b.col("tip.u1")), 1e-8);
  EXPECT_LT(test::maxDiff(a.col("tip.u2"), b.col("tip.u2")), 1e-8);
  const auto c = withSolver("models/paper/axial_rod_sbf.xml", "dynamic", "klu", {{"n", "32"}});
  const auto d = withSolver("models/paper/axial_rod_sbf.xml", "dynamic", "banded", {{"n", "32"}});
  EXPECT_LT(test::maxDiff(c.col("tip.u1"), d.col("tip.u1")), 1e-8);
  const auto e = withSolver("models/benchmarks/cantilever_tip_load.xml", "static", "banded", {{"k", "10"}});
  const auto f = withSolver("models/benchmarks/cantilever_tip_load.xml", "static", "klu", {{"k", "10"}});
  EXPECT_NEAR(e.col("tip.u2")[0], f.col("tip.u2")[0], 1e-10);
}

}  // namespace
}  // namespace slidebeam
