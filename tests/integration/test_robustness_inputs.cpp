// Robustness, second round (issue 14): each class of failure found by the hostile-user
// pass, with one regression per class. docs/robustness.md lists them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tests/support/cli_run.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

using test::beamScene;
using test::runCli;
using test::slurp;
using test::writeScene;

TEST(RobustnessInputs, InitialStateErrorsAreInputErrorsNotAborts) {
  // Markers that do not meet at t = 0, and an initial field not finite at a node.
  const auto joint = runCli(writeScene(R"(<scene><rigidBody name="a" m="1" J="1" position="0 0"/>
    <rigidBody name="c" m="1" J="1" position="1 0"/><joint body1="a" body2="c"/>
    <dynamic dt="0.01" tEnd="0.02"/></scene>)"));
  EXPECT_EQ(joint.code, 2) << joint.err;
  EXPECT_NE(joint.err.find("not satisfied at the start"), std::string::npos) << joint.err;
  EXPECT_NE(joint.runJson.find("\"failed\""), std::string::npos) << joint.runJson;
  const auto field = runCli(beamScene(R"(<initial beam="b" u2="1/xi"/><dynamic dt="0.01" tEnd="0.02"/>)"));
  EXPECT_EQ(field.code, 2) << field.err;
  EXPECT_NE(field.err.find("initial field"), std::string::npos) << field.err;
}

TEST(RobustnessInputs, CommasAreNotDecimalSeparators) {
  const auto r = runCli(beamScene(R"(<pointLoad beam="b" xi="1" F2="-1,5"/><static/>)"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("comma is not a decimal separator"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("attribute 'F2'"), std::string::npos) << r.err;
  // ... while commas between function arguments stay valid.
  const auto ok = runCli(beamScene(R"x(<pointLoad beam="b" xi="1" F2="-max(1, 2)"/><static/>)x"));
  EXPECT_EQ(ok.code, 0) << ok.err;
  const auto set = runCli(test::sourcePath("models/benchmarks/cantilever_tip_load.xml"), "--set n=1,64");
  EXPECT_EQ(set.code, 2) << set.err;
}

TEST(RobustnessInputs, RepeatedSetIsRejected) {
  const auto r = runCli(test::sourcePath("models/benchmarks/cantilever_tip_load.xml"), "--set n=8 --set n=16");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("already set"), std::string::npos) << r.err;
}

TEST(RobustnessInputs, TEndNotAWholeNumberOfStepsEndsExactlyAtTEnd) {
  const auto r =
      runCli(beamScene(R"(<pointLoad beam="b" xi="1" F2="-1"/><sensor name="tip" beam="b" xi="1" fields="u2"/>
    <dynamic dt="0.003" tEnd="0.01"/>)"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto t = test::readCsv(r.dir + "/sensors.csv").col("t");
  EXPECT_DOUBLE_EQ(t.back(), 0.01);
  EXPECT_NEAR(t[t.size() - 2], 0.009, 1e-12);  // three whole steps, then one of 0.001
  const auto big =
      runCli(beamScene(R"(<sensor name="tip" beam="b" xi="1" fields="u2"/><dynamic dt="1" tEnd="0.25"/>)"));
  ASSERT_EQ(big.code, 0) << big.err;
  EXPECT_DOUBLE_EQ(test::readCsv(big.dir + "/sensors.csv").col("t").back(), 0.25);
}

TEST(RobustnessInputs, TinyOutputIntervalsDoNotHang) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = runCli(beamScene(R"(<sensor name="tip" beam="b" xi="1" fields="u2"/>
    <dynamic dt="0.01" tEnd="0.1"/><output sensorEvery="1e-300" vtkEvery="1e-300"/>)"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 60.0);
  EXPECT_EQ(test::readCsv(r.dir + "/sensors.csv").size(), 11u);  // every step, once
}

TEST(RobustnessInputs, SensorNamesCannotBreakTheCsvHeader) {
  const auto r = runCli(beamScene(R"(<sensor name="a,b" beam="b" xi="1" fields="u2"/><static/>)"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("letters, digits"), std::string::npos) << r.err;
}

TEST(RobustnessInputs, SceneFileNamesAreEscapedInTheSeries) {
  const std::string p =
      writeScene("<scene>" + test::kClampedBeam + R"(<dynamic dt="0.01" tEnd="0.02"/></scene>)", "a&b\"<c.xml");
  const auto r = runCli(p);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string pvd = slurp(r.dir + "/a&b\"<c.pvd");
  EXPECT_NE(pvd.find("file=\"a&amp;b&quot;&lt;c_00000.vtu\""), std::string::npos) << pvd;
}

TEST(RobustnessInputs, AMisalignedGuideIsRejected) {
  const auto r = runCli(writeScene(R"(<scene>
    <slidingBeam name="s" EA="1e4" GA="1e4" EI="1" rhoA="1" rhoI="1e-3">
      <domain name="in" length="1" elements="2"/><domain name="out" length="1" elements="2"/></slidingBeam>
    <prismaticGuide beam="s" domain="in" opening="1 0.5" direction="1 0"/>
    <fix beam="s" xi="0" coordinates="u1"/><static/></scene>)"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("off the guide's line"), std::string::npos) << r.err;
}

TEST(RobustnessInputs, ASecondOutputElementIsRejected) {
  const auto r = runCli(beamScene(R"(<static/><output vtk="0"/><output vtkEvery="0.1"/>)"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("a second <output>"), std::string::npos) << r.err;
}

TEST(RobustnessInputs, NonRegularAndHugeInputsAreRefused) {
  EXPECT_EQ(runCli("/dev/zero").code, 2);
  const std::string dir = test::tempDir("sb-dir");
  const auto d = runCli(dir);
  EXPECT_EQ(d.code, 2);
  EXPECT_NE(d.err.find("is a directory"), std::string::npos) << d.err;
  // Three domains of 1e7 elements each: refused by the whole-model estimate.
  const auto big = runCli(writeScene(R"(<scene><slidingBeam name="s" EA="1" GA="1" EI="1" rhoA="1" rhoI="1">
    <domain name="a" length="1" elements="9e6"/><domain name="b" length="1" elements="9e6"/>
    <domain name="c" length="1" elements="9e6"/></slidingBeam><static/></scene>)"));
  EXPECT_EQ(big.code, 2) << big.err;
  EXPECT_NE(big.err.find("GB in the solver"), std::string::npos) << big.err;
}

TEST(RobustnessInputs, ManyAttributesAreRefusedQuickly) {
  std::string attrs;
  for (int i = 0; i < 200000; ++i) attrs += " a" + std::to_string(i) + "=\"1\"";
  const auto start = std::chrono::steady_clock::now();
  const auto r = runCli(writeScene("<scene><beam name=\"b\"" + attrs + "/><static/></scene>"));
  EXPECT_EQ(r.code, 2) << r.err.substr(0, 300);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0);
}

TEST(RobustnessInputs, TwoRunsIntoOneDirectoryAreRefused) {
  const std::string dir = test::tempDir("sb-lock");
  const std::string model = test::sourcePath("models/paper/sliding_spaghetti.xml");
  const std::string exe = std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam";
  const pid_t pid = test::startSlidebeam({"run", model, "--out", dir, "--quiet", "--set", "tEnd=2"});
  ASSERT_GE(pid, 0);
  for (int w = 0; w < 400 && !std::filesystem::exists(dir + "/run.json"); ++w)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  const int second =
      WEXITSTATUS(std::system((exe + " run " + model + " --quiet --out " + dir + " 2> /dev/null").c_str()));
  kill(pid, SIGINT);
  test::waitExit(pid);
  EXPECT_EQ(second, 2);
}

TEST(RobustnessInputs, StaleFramesOfAnEarlierRunAreRemoved) {
  const std::string p2 = writeScene("<scene><parameter name=\"tEnd\" value=\"0.2\"/>" + test::kClampedBeam +
                                    R"(<dynamic dt="0.01" tEnd="tEnd"/><output vtkEvery="0"/></scene>)");
  const std::string dir = test::tempDir("sb-stale");
  const std::string exe = std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam run " + p2 + " --quiet --out " + dir;
  ASSERT_EQ(std::system(exe.c_str()), 0);
  ASSERT_EQ(std::system((exe + " --set tEnd=0.05").c_str()), 0);
  int vtu = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) vtu += e.path().extension() == ".vtu";
  EXPECT_EQ(vtu, 6);  // t = 0 and five steps: none of the 21 frames of the first run left
}

}  // namespace
}  // namespace slidebeam
