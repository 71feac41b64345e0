// The predictor (docs/theory.md (T-56)) on whole models: extrapolating the last steps'
// pseudo-accelerations and multipliers takes fewer solves than holding a_n (the predictor
// before session 20, IntegratorOptions::predictorExtrapolations = 2), and the runs are as
// accurate as before: each stays as close to a run at a tolerance 100 times tighter.
#include <gtest/gtest.h>

#include <cstdio>

#include "solvers/analysis.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

class ThePredictor : public ::testing::Test {
 protected:
  static RunResult run(const std::string& model, Overrides o, int extrapolations, double newtonTol = 0) {
    Scene sc = test::loadModel(model, o);
    IntegratorOptions& opt = dynamic_cast<DynamicAnalysis&>(*sc.model.analyses().back()).options();
    opt.predictorExtrapolations = extrapolations;
    if (newtonTol > 0) opt.newton.rtol = opt.newton.atol = newtonTol;
    RunResult r = sc.model.run();
    EXPECT_TRUE(r.ok()) << r.reason;
    return r;
  }
  // Runs the model with the predictor limited to a_n and with all extrapolations, and at
  // a tolerance 100 times tighter; expects fewer solves, and each run as close to the
  // tight one in `column` (the extrapolated run within twice the held one's distance).
  void compare(const std::string& model, const Overrides& o, const std::string& column, double tol, double solvesRatio,
               double matricesRatio) {
    const RunResult held = run(model, o, 2), extrapolated = run(model, o, kStepExtrapolations),
                    tight = run(model, o, kStepExtrapolations, tol / 100);
    const double eHeld = test::maxDiff(held.sensors.column(column), tight.sensors.column(column)),
                 eExtrapolated = test::maxDiff(extrapolated.sensors.column(column), tight.sensors.column(column));
    const RunCounters &a = held.counters, &b = extrapolated.counters;
    std::printf(
        "[table] %s: solves %ld -> %ld, matrices %ld -> %ld; %s off a run at tol/100 by %.3g (a_n held) and "
        "%.3g (extrapolated)\n",
        model.c_str(), a.newtonIterations, b.newtonIterations, a.jacobianUpdates, b.jacobianUpdates, column.c_str(),
        eHeld, eExtrapolated);
    EXPECT_LT(b.newtonIterations, solvesRatio * a.newtonIterations);
    EXPECT_LT(b.jacobianUpdates, matricesRatio * a.jacobianUpdates);
    EXPECT_LT(eExtrapolated, 2 * eHeld);
  }
};

// The pivot's multiplier rings in the (−1)^k mode (T-33a); held, it left every step's
// first increment at the index-3 solve's round-off, where a kept matrix stalls.
TEST_F(ThePredictor, ExtrapolatedMultipliersHalveThePendulumsSolves) {
  compare("models/benchmarks/pendulum.xml", {}, "rod.phi", 1e-12, 0.6, 0.4);
}

TEST_F(ThePredictor, SmoothMotionOfTheSlidingBeamTakesFewerSolvesAndMatrices) {
  compare("models/paper/axially_moving_beam.xml", {{"v0", "0"}}, "mid.u2", 1e-10, 0.95, 0.8);
}

}  // namespace
}  // namespace slidebeam
