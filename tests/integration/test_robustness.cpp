// Numerical failure classes (exit 3, message naming time, residual and equation), the
// run status file, and interruption by a signal (exit 130, readable output).
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "constraints/prescribed_coordinates.h"
#include "core/errors.h"
#include "elements/beam_ge2d.h"
#include "output/vtk_reader.h"
#include "solvers/time_integrator.h"
#include "tests/support/cli_run.h"
#include "tests/support/model_run.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

using test::CliResult;
using test::runCli;
using test::writeScene;

const std::string kCantilever =
    R"(<beam name="b" start="0 0" end="1 0" elements="8" EA="1e4" GA="1e4" EI="1" rhoA="1" rhoI="1e-3"/>)";

TEST(Robustness, NewtonFailureNamesTimeResidualAndEquation) {
  // A huge sudden tip load with at most two Newton iterations cannot converge.
  const auto r = runCli(writeScene("<scene>" + kCantilever + R"(
    <fix beam="b" xi="0" coordinates="u1 u2 theta"/>
    <pointLoad beam="b" xi="1" F2="-500"/>
    <dynamic dt="0.01" tEnd="1" maxIterations="2"/></scene>)"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("numerical failure at t = 0.01"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Newton did not converge in 2 iterations"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("max |residual| = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at beam 'b' node"), std::string::npos) << r.err;
  EXPECT_NE(r.runJson.find("\"status\": \"failed\""), std::string::npos);
}

TEST(Robustness, StepHalvingIsTriedBeforeGivingUp) {
  const auto r = runCli(writeScene("<scene>" + kCantilever + R"(
    <fix beam="b" xi="0" coordinates="u1 u2 theta"/>
    <pointLoad beam="b" xi="1" F2="-500"/>
    <dynamic dt="0.01" tEnd="1" maxIterations="2" maxHalvings="3"/></scene>)"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("after 3 step halvings"), std::string::npos) << r.err;
  // With enough halvings (and iterations) the same scene runs.
  const auto ok = runCli(writeScene("<scene>" + kCantilever + R"(
    <fix beam="b" xi="0" coordinates="u1 u2 theta"/>
    <pointLoad beam="b" xi="1" F2="-5"/>
    <dynamic dt="0.01" tEnd="0.1" maxIterations="3" maxHalvings="6"/></scene>)"));
  EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST(Robustness, SingularMatrixNamesTheUnconstrainedCoordinate) {
  const auto r =
      runCli(writeScene("<scene>" + kCantilever + R"(<pointLoad beam="b" xi="1" F2="-1"/><static/></scene>)"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unconstrained: beam 'b' node"), std::string::npos) << r.err;
}

TEST(Robustness, NonFiniteTimeFunctionStopsTheRun) {
  const auto r = runCli(writeScene("<scene>" + kCantilever + R"X(
    <fix beam="b" xi="0" coordinates="u1 u2 theta"/>
    <pointLoad beam="b" xi="1" F2="-1" scale="sqrt(0.0555 - t)"/>
    <dynamic dt="0.01" tEnd="1"/></scene>)X"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("at t = 0.06"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is not finite"), std::string::npos) << r.err;
}

TEST(Robustness, RunawayInputsStopInsteadOfHanging) {
  // An acceleration that oscillates far faster than the step cannot be integrated.
  const auto r = runCli(writeScene("<scene>" + kCantilever + R"X(
    <fix beam="b" xi="0" coordinates="u2 theta"/>
    <prescribe beam="b" xi="0" coordinate="u1" acceleration="sin(1e9*t)"/>
    <dynamic dt="1e-3" tEnd="0.01"/></scene>)X"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("varies too fast"), std::string::npos) << r.err;
  // Absurd solver settings are refused up front.
  const auto h = runCli(writeScene("<scene>" + kCantilever + R"(<fix beam="b" xi="0" coordinates="u1 u2 theta"/>
    <dynamic dt="1e-3" tEnd="0.01" maxHalvings="60"/></scene>)"));
  EXPECT_EQ(h.code, 2) << h.err;
  EXPECT_NE(h.err.find("attribute 'maxHalvings': at most 20"), std::string::npos) << h.err;
  const auto c = runCli(writeScene("<scene>" + kCantilever + R"(<fix beam="b" xi="0" coordinates="u1 u2 theta"/>
    <dynamic dt="1e-3" tEnd="0.01" matrixCost="-3"/></scene>)"));
  EXPECT_EQ(c.code, 2) << c.err;
  EXPECT_NE(c.err.find(".xml:"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("<dynamic>: attribute 'matrixCost': must be a number of residuals and solves in [0, 1e9]"),
            std::string::npos)
      << c.err;
}

// A domain that no guide answers for (the right span under a load driven past the
// bridge's end) collapses: the run stops with the reason, never a crash or NaN. (A domain
// outside a guide vanishes instead: tests/integration/test_deployment.cpp.)
TEST(Robustness, CollapsingDomainStops) {
  const auto r =
      runCli(test::sourcePath("models/benchmarks/moving_load_bridge.xml"), "--set x1=10.5 --set n=16 --set v=2");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("domain 'right' collapsed"), std::string::npos) << r.err;
  EXPECT_NE(r.runJson.find("\"status\": \"failed\""), std::string::npos);
}

// A component whose residual becomes NaN after t = 0.05: Newton must stop with the
// equation named, never write the NaN as a result.
class NanInjector final : public Component {
 public:
  NanInjector(CoordId c) : Component("injector"), c_(c) {}
  std::string typeName() const override { return "test"; }
  void bind(const DofMap& d, SparseAssembler&) override { i_ = d.index(c_); }
  void addResidual(const Eval& e, double* r) const override {
    if (e.t > 0.05) r[i_] += std::numeric_limits<double>::quiet_NaN();
  }
  void addJacobian(const Eval&, const JacobianCoefficients&, SparseAssembler&) const override {}

 private:
  CoordId c_;
  int i_ = -1;
};

TEST(Robustness, NaNInTheResidualIsNeverWrittenAsAResult) {
  // Scenes are finalized on load: build the system by hand to add the injector.
  System sys;
  auto& beam = sys.add(std::make_unique<BeamGE2D>("b", BeamSection{1e4, 1e4, 1, 1, 1e-3},
                                                  BeamGE2D::mesh({0, 0}, {1, 0}, 4, 0), sys.dofs()));
  std::vector<PrescribedCoordinates::Item> items;
  for (int c = 0; c < 3; ++c) items.push_back({beam.coord(0, c), std::make_shared<ConstantFunction>(0.0), "c"});
  sys.add(std::make_unique<PrescribedCoordinates>("clamp", items));
  sys.add(std::make_unique<NanInjector>(beam.coord(4, 1)));
  sys.finalize();
  IntegratorOptions o;
  o.dt = 0.01;
  TimeIntegrator ti(sys, o);
  State s = sys.makeState();
  ti.initialize(s);
  try {
    ti.run(s, 1.0, nullptr);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NEAR(e.time(), 0.06, 1e-12);
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("beam 'b' node 4 (xi=1) u2"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(s.z.allFinite());  // the state stays at the last good step
  EXPECT_NEAR(s.t, 0.05, 1e-12);
}

TEST(Robustness, InterruptedRunFinishesTheStepAndLeavesReadableOutput) {
  const std::string dir = test::tempDir("sb-sig");
  const pid_t pid = test::startSlidebeam({"run", test::sourcePath("models/paper/sliding_spaghetti.xml"), "--out", dir,
                                          "--set", "dt=2.5e-4", "--set", "tEnd=40"});
  ASSERT_GE(pid, 0);
  // Wait until the run has written a few frames, then interrupt it.
  const auto t0 = std::chrono::steady_clock::now();
  while (!std::filesystem::exists(dir + "/sliding_spaghetti_00002.vtu") &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  EXPECT_EQ(test::waitExit(pid), 130);
  std::ifstream j(dir + "/run.json");
  const std::string json((std::istreambuf_iterator<char>(j)), {});
  EXPECT_NE(json.find("\"status\": \"interrupted\""), std::string::npos) << json;
  // Every frame listed by the index exists and reads back with VTK.
  const auto files = readPvdFiles(dir + "/sliding_spaghetti.pvd");
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) EXPECT_EQ(readVtu(dir + "/" + f).points, 601 + 4);
  // sensors.csv ends with a complete row at the time run.json reports.
  const auto c = test::readCsv(dir + "/sensors.csv");
  ASSERT_GT(c.size(), 1u);
  const double tLast = c.col("t").back();
  EXPECT_TRUE(std::isfinite(c.col("tip.u2").back()));
  char buf[64];
  std::snprintf(buf, sizeof buf, "\"time\": %.12g", tLast);
  EXPECT_NE(json.find(buf), std::string::npos) << json << " vs " << buf;
  EXPECT_LT(tLast, 40.0);
}

}  // namespace
}  // namespace slidebeam
