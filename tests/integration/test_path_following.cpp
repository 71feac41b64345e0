// Path following (docs/theory.md §T-13) on shipped models: displacement control and arc
// length trace the same path; both agree with load-controlled statics where the path
// has no limit point; the arc-length root never turns the path back onto itself; and a
// path that cannot continue keeps every converged increment with its counters and reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "scene/standard_tags.h"
#include "tests/support/cli_run.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

// A shipped model with its <static .../> replaced.
std::string withStatic(const std::string& model, const std::string& tag) {
  std::ifstream f(test::sourcePath(model));
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string s = std::regex_replace(ss.str(), std::regex("<static[^>]*/>"), tag);
  EXPECT_NE(s, ss.str()) << model;
  return s;
}

test::Csv runText(const std::string& xml, const Overrides& o = {}) {
  Scene sc = loadSceneText(xml, "path.xml", o, allTags());
  return test::runLoaded(sc);
}

// λ of a path at a value of a monotonic column, by linear interpolation.
double lambdaAt(const test::Csv& c, const std::string& col, double v) {
  const auto x = c.col(col), l = c.col("lambda");
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    if ((x[i] - v) * (x[i + 1] - v) <= 0 && x[i] != x[i + 1])
      return l[i] + (v - x[i]) / (x[i + 1] - x[i]) * (l[i + 1] - l[i]);
  ADD_FAILURE() << col << " never reaches " << v;
  return 0;
}

TEST(PathFollowing, DisplacementControlAndArcLengthTraceTheSamePath) {
  // Lee's frame by the vertical displacement of the load point through the limit load
  // (at u2 = -48.8), up to just before its snap-back (at -61), where it cannot go on.
  const auto arc =
      test::runModel("models/benchmarks/lee_frame.xml", {{"n", "10"}, {"step", "20"}, {"increments", "5000"}});
  const auto disp = runText(withStatic("models/benchmarks/lee_frame.xml",
                                       "<static control=\"displacement\" controlSensor=\"load_point.u2\" step=\"-0.5\" "
                                       "stopSensor=\"load_point.u2\" stopValue=\"-60\" maxIncrements=\"1000\"/>"),
                            {{"n", "10"}});
  EXPECT_NEAR(disp.col("load_point.u2").back(), -60.0, 1e-8) << "the stop value is reached exactly";
  const auto l = disp.col("lambda");
  EXPECT_GT(*std::max_element(l.begin(), l.end()), 18700.0) << "through the limit load";
  EXPECT_LT(l.back(), 16000.0) << "and down the far side";
  double worst = 0;
  for (double u2 : {-5.0, -20.0, -40.0, -48.8, -55.0, -59.0}) {
    const double a = lambdaAt(arc, "load_point.u2", u2), d = lambdaAt(disp, "load_point.u2", u2);
    worst = std::max(worst, std::abs(a - d));
  }
  std::printf("[table] Lee frame n=10: max |lambda_arc - lambda_disp| at 6 values of u2: %.3e (of P_max 18790)\n",
              worst);
  // Both are exact equilibria; the difference is the linear interpolation between the
  // increments of the coarser arc-length path.
  EXPECT_LT(worst, 0.01 * 18790);
}

// Every shipped static model whose path has no limit point: load control, displacement
// control and arc length end in the same state.
TEST(PathFollowing, AllControlsAgreeWithLoadControlWithoutLimitPoints) {
  struct Case {
    const char* model;
    Overrides o;
    const char* probe;
  };
  for (const Case& c :
       {Case{"models/benchmarks/cantilever_tip_load.xml", {{"k", "3"}, {"n", "16"}}, "tip.u2"},
        Case{"models/benchmarks/cantilever_end_moment.xml", {{"m", "0.5"}, {"n", "16"}}, "tip.theta"},
        Case{"models/paper/sliding_spaghetti_static.xml", {{"n_in", "10"}, {"n_out", "50"}}, "tip.u2"}}) {
    const auto load = test::runModel(c.model, c.o);
    const double target = load.col(c.probe).back();
    const auto arc = runText(withStatic(c.model, "<static control=\"arcLength\" step=\"0.1\" lambdaMax=\"1\"/>"), c.o);
    const auto disp =
        runText(withStatic(c.model, std::string("<static control=\"displacement\" controlSensor=\"") + c.probe +
                                        "\" step=\"" + test::formatNumber(target / 10) + "\" stopSensor=\"" + c.probe +
                                        "\" stopValue=\"" + test::formatNumber(target) + "\" maxIncrements=\"100\"/>"),
                c.o);
    EXPECT_NEAR(arc.col("lambda").back(), 1.0, 1e-12) << c.model << ": lambdaMax is reached exactly";
    EXPECT_NEAR(disp.col("lambda").back(), 1.0, 1e-7) << c.model;
    for (const auto& col : load.header) {
      if (col == "t" || col == "lambda") continue;
      const double ref = load.col(col).back(), scale = std::max(1.0, std::abs(ref));
      EXPECT_NEAR(arc.col(col).back(), ref, 1e-7 * scale) << c.model << " " << col << " (arc length)";
      EXPECT_NEAR(disp.col(col).back(), ref, 1e-6 * scale) << c.model << " " << col << " (displacement control)";
    }
  }
}

TEST(PathFollowing, ArcLengthNeverTurnsBackOntoItself) {
  // Through the snap-back of Lee's frame with large steps: consecutive increments in the
  // displacement plane never point against each other, and the path gets to its end.
  const auto c = test::runModel("models/benchmarks/lee_frame.xml", {{"n", "10"}, {"step", "400"}});
  const auto u1 = c.col("load_point.u1"), u2 = c.col("load_point.u2"), l = c.col("lambda");
  double worst = 1;
  for (std::size_t i = 2; i < u1.size(); ++i) {
    const Eigen::Vector3d a(u1[i - 1] - u1[i - 2], u2[i - 1] - u2[i - 2], (l[i - 1] - l[i - 2]) / 186);
    const Eigen::Vector3d b(u1[i] - u1[i - 1], u2[i] - u2[i - 1], (l[i] - l[i - 1]) / 186);
    if (a.norm() > 0 && b.norm() > 0) worst = std::min(worst, a.dot(b) / (a.norm() * b.norm()));
  }
  std::printf("[table] Lee frame arc length, %zu increments: smallest cosine between successive increments %.3f\n",
              u1.size() - 1, worst);
  EXPECT_GT(worst, 0.0);
  EXPECT_NEAR(u2.back(), -90.0, 1e-8) << "the path reaches its stop value";
}

TEST(PathFollowing, StaticsThatCannotContinueKeepsItsIncrements) {
  // Load control of Lee's frame to 30 000, beyond its limit load of 18 545: the run fails
  // at the limit and keeps the last converged increment, its counters and the reason.
  std::string xml = withStatic("models/benchmarks/lee_frame.xml", "<static loadSteps=\"30\" maxBisections=\"4\"/>");
  xml = std::regex_replace(xml, std::regex("F2=\"-1\""), "F2=\"-30000\"");
  const auto r = test::runCli(test::writeScene(xml, "lee_load.xml"), "--set n=10");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("statics"), std::string::npos) << r.err;
  EXPECT_NE(r.runJson.find("\"failed\""), std::string::npos);
  const auto c = test::readCsv(r.dir + "/sensors.csv");
  ASSERT_EQ(c.size(), 1u) << "the last converged increment";
  EXPECT_GT(c.col("lambda").back() * 30000, 17000.0) << "close to the limit load";
  EXPECT_LT(c.col("lambda").back() * 30000, 18800.0);
  EXPECT_EQ(r.runJson.find("\"loadSteps\": 0,"), std::string::npos) << r.runJson;
}

TEST(PathFollowing, APathThatCannotConvergeFailsWithItsStartWritten) {
  // A tolerance below round-off: no increment converges, down to the smallest step.
  const auto r = test::runCli(
      test::writeScene(withStatic("models/benchmarks/lee_frame.xml",
                                  "<static control=\"arcLength\" step=\"200\" tol=\"1e-18\" atol=\"1e-18\" "
                                  "minStep=\"0.1\" maxIncrements=\"10\"/>"),
                       "lee_tol.xml"),
      "--set n=10");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("path following: an increment did not converge"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("after 0 increments"), std::string::npos) << r.err;
  EXPECT_NE(r.runJson.find("\"failed\""), std::string::npos);
  const auto c = test::readCsv(r.dir + "/sensors.csv");
  ASSERT_EQ(c.size(), 1u) << "the unloaded start";
  EXPECT_EQ(c.col("lambda")[0], 0.0);
  EXPECT_NE(r.runJson.find("\"stepHalvings\": 4"), std::string::npos)
      << "bisections down to 0.1 of the first step: " << r.runJson;
}

// The deep circular arch of DaDeppo & Schmidt (1975): its first limit load from run.json
// converges at second order to the inextensible reference P_cr R²/EI = 8.97.
TEST(PathFollowing, DeepArchLimitLoadConvergesToDaDeppoSchmidt) {
  std::vector<double> limit;
  for (int n : {40, 80, 160}) {
    const auto r = test::runCli(test::sourcePath("models/benchmarks/deep_arch.xml"), "--set n=" + std::to_string(n));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto at = r.runJson.find("\"kind\": \"limit\"");
    ASSERT_NE(at, std::string::npos) << r.runJson;
    const auto l = r.runJson.find("\"lambda\": ", at);
    limit.push_back(std::stod(r.runJson.substr(l + 10)));
  }
  const double order = std::log2((limit[0] - limit[1]) / (limit[1] - limit[2]));
  const double extrapolated = limit[2] - (limit[1] - limit[2]) / 3;
  std::printf(
      "[table] deep arch limit load n=40,80,160: %.3f %.3f %.3f, order %.2f, extrapolated %.3f (reference 897)\n",
      limit[0], limit[1], limit[2], order, extrapolated);
  EXPECT_NEAR(order, 2.0, 0.2);
  // The reference has three digits: 8.97 ± 0.005, i.e. ±0.06 %.
  EXPECT_NEAR(extrapolated, 897.0, 0.5);
}

}  // namespace
}  // namespace slidebeam
