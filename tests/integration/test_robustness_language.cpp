// Robustness, second round (issue 14), continued: the scene language rejects what it
// cannot mean, errors keep their line, and the numbers a run reports are resolved. One
// test per class; docs/robustness.md lists them.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include "tests/support/cli_run.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

using test::beamScene;
using test::runCli;
using test::writeScene;

// Exit code 2 and every fragment in the message.
void expectInputError(const test::CliResult& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.code, 2) << r.err;
  for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << "missing '" << f << "' in " << r.err;
}

TEST(RobustnessLanguage, LeafTagsRejectChildrenAndText) {
  // Every leaf tag, not one: finish() rejects children nobody asked for.
  expectInputError(runCli(beamScene(R"(<pointLoad beam="b" xi="1" F2="-1"><scale value="2"/></pointLoad><static/>)")),
                   {"scene.xml:2: <scale>", "<pointLoad> takes no child elements"});
  expectInputError(runCli(beamScene(R"(<static><dynamic dt="1" tEnd="2"/></static>)")), {"<static> takes no child"});
  expectInputError(runCli(beamScene(R"(<sensor name="s" beam="b" xi="1" fields="u2"><x/></sensor><static/>)")),
                   {"<sensor> takes no child"});
  expectInputError(runCli(beamScene(R"(<pointLoad beam="b" xi="1" F2="-1">2</pointLoad><static/>)")),
                   {"text inside <pointLoad> has no meaning ('2')"});
  expectInputError(runCli(writeScene("<scene>stray<static/></scene>")), {"text inside <scene>"});
  // Whitespace and comments stay fine.
  EXPECT_EQ(runCli(beamScene("<!-- a note -->\n  <static>  </static>")).code, 0);
}

TEST(RobustnessLanguage, ForbiddenCharactersAreRejectedBeforeParsing) {
  // tinyxml2 decodes &#0; into a NUL that would cut the attribute short.
  expectInputError(runCli(beamScene(R"(<pointLoad beam="b" xi="1" F2="-1&#0;5"/><static/>)")),
                   {"scene.xml:2:", "'&#0;' is not a character XML allows"});
  expectInputError(runCli(beamScene(R"(<pointLoad beam="b" xi="1" F2="-1&#x1;"/><static/>)")), {"'&#x1;'"});
  expectInputError(runCli(beamScene("<pointLoad beam=\"b\" xi=\"1\" F2=\"-1\x01\"/><static/>")),
                   {"control character 0x01"});
  // Allowed references still work.
  EXPECT_EQ(runCli(beamScene(R"(<pointLoad beam="b" xi="1" F2="-1&#x20;"/><static/>)")).code, 0);
}

TEST(RobustnessLanguage, ASecondSceneElementIsRejected) {
  expectInputError(runCli(writeScene("<scene><static/></scene>\n<scene/>")),
                   {"scene.xml:2:", "a scene file holds one <scene>"});
}

TEST(RobustnessLanguage, TimeFunctionArgumentsAreCheckedWhenRead) {
  // Times that decrease anywhere in the list, not only where the run would reach.
  expectInputError(runCli(beamScene(R"x(<pointLoad beam="b" xi="1" F2="-1" scale="piecewise(t, 0, 0, 5, 1, 2, 0)"/>
    <dynamic dt="0.01" tEnd="0.02"/>)x")),
                   {"attribute 'scale'", "the times must not decrease (time 3 is 2, after 5)"});
  expectInputError(runCli(beamScene(R"x(<pointLoad beam="b" xi="1" F2="-1" scale="ramp(t, 1, 0.5)"/>
    <dynamic dt="0.01" tEnd="0.02"/>)x")),
                   {"ramp(t, t0, t1) needs t1 > t0"});
  expectInputError(runCli(beamScene(R"x(<pointLoad beam="b" xi="1" F2="-1" scale="cosramp(t, 1, 1)"/>
    <dynamic dt="0.01" tEnd="0.02"/>)x")),
                   {"cosramp"});
  // Equal times are a jump and stay valid.
  EXPECT_EQ(runCli(beamScene(R"x(<pointLoad beam="b" xi="1" F2="-1" scale="piecewise(t, 0, 0, 0.01, 0, 0.01, 1)"/>
    <dynamic dt="0.01" tEnd="0.02"/>)x"))
                .code,
            0);
}

TEST(RobustnessLanguage, UnboundedRatesAtTheStartAreNamedNotMisreported) {
  // sqrt(t) is defined from t = 0 on and its rate is infinite there: the message says so
  // (before, central differences reached t = -0.002 and reported that).
  expectInputError(runCli(beamScene(R"x(<prescribe beam="b" xi="1" coordinate="u2" value="0.01*sqrt(t)"/>
    <dynamic dt="0.01" tEnd="0.02"/>)x")),
                   {"attribute 'value'", "not defined before t = 0", "not bounded"});
  expectInputError(runCli(beamScene(R"x(<prescribe beam="b" xi="1" coordinate="u2" value="0.01*t^1.5"/>
    <dynamic dt="0.01" tEnd="0.02"/>)x")),
                   {"not bounded"});  // its acceleration is unbounded at 0
  // Defined only from t = 0 on, with bounded rate and acceleration: it runs.
  const auto r = runCli(beamScene(R"x(<prescribe beam="b" xi="1" coordinate="u2" value="0.01*t^2.5"/>
    <sensor name="tip" beam="b" xi="1" fields="u2"/><dynamic dt="0.01" tEnd="0.02"/>)x"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(test::readCsv(r.dir + "/sensors.csv").col("tip.u2").back(), 0.01 * std::pow(0.02, 2.5), 1e-15);
}

TEST(RobustnessLanguage, RatesOfAConstantValueAreRejected) {
  expectInputError(runCli(beamScene(R"(<prescribe beam="b" xi="1" coordinate="u2" value="0.1" velocity="1"/>
    <dynamic dt="0.01" tEnd="0.02"/>)")),
                   {"'0.1' does not depend on t, so its velocity cannot be given"});
}

TEST(RobustnessLanguage, ErrorsRaisedWhileTheModelIsBuiltKeepTheirLine) {
  // The second <fix> is refused when the coordinates are numbered, after every tag was
  // read: the message still names its line.
  expectInputError(runCli(beamScene(R"(
    <fix name="again" beam="b" xi="0" coordinates="u2"/><static/>)")),
                   {"scene.xml:3: <fix>", "'again'", "already prescribed"});
  // The same for checks of the initial state (a guide off its beam's line).
  expectInputError(runCli(writeScene(R"(<scene>
    <slidingBeam name="s" EA="1e4" GA="1e4" EI="1" rhoA="1" rhoI="1e-3">
      <domain name="in" length="1" elements="2"/><domain name="out" length="1" elements="2"/></slidingBeam>
    <prismaticGuide name="g" beam="s" domain="in" opening="1 0.5" direction="1 0"/>
    <fix beam="s" xi="0" coordinates="u1"/><static/></scene>)")),
                   {"scene.xml:4: <prismaticGuide>", "off the guide's line"});
  // `check` builds the initial state too: it does not call such a scene ok.
  const std::string guide = writeScene(R"(<scene>
    <slidingBeam name="s" EA="1e4" GA="1e4" EI="1" rhoA="1" rhoI="1e-3">
      <domain name="in" length="1" elements="2"/><domain name="out" length="1" elements="2"/></slidingBeam>
    <prismaticGuide name="g" beam="s" domain="in" opening="1 0.5" direction="1 0"/>
    <fix beam="s" xi="0" coordinates="u1"/><static/></scene>)");
  const std::string cmd = std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam check '" + guide + "' 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
}

TEST(RobustnessLanguage, AStiffnessBeyondDoublePrecisionFailsInsteadOfReportingZero) {
  // k = 1e18 under a weight of 9.81 N: the deflection 1e-17 m is below the precision of
  // the body's position, so the spring force would round to 0 with every increment
  // "converged". The lost correction leaves the weight unbalanced: exit 3, named.
  const std::string s = writeScene(R"(<scene><parameter name="k" value="1e18"/>
    <rigidBody name="m" m="1" J="1" position="0 -1"/>
    <springDamper name="s" k="k" c="0" body1="m" point1="0 0" point2="0 0"/>
    <gravity g="0 -9.81"/><sensor name="sp" constraint="s" fields="force"/>
    <dynamic dt="1e-3" tEnd="0.005"/></scene>)");
  const auto stiff = runCli(s);
  EXPECT_EQ(stiff.code, 3) << stiff.err;
  EXPECT_NE(stiff.err.find("too large for double precision"), std::string::npos) << stiff.err;
  EXPECT_NE(stiff.err.find("rigidBody 'm' y"), std::string::npos) << stiff.err;
  // A stiff spring the precision resolves carries the weight (statics of k = 1e10).
  const auto ok = runCli(s, "--set k=1e10");
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto f = test::readCsv(ok.dir + "/sensors.csv").col("sp.force");
  EXPECT_GT(*std::max_element(f.begin(), f.end()), 9.81);  // tension: it catches the falling body
}

// Runs `slidebeam run` in a child whose files may grow to `limit` bytes, with SIGXFSZ
// ignored so that writes fail with an error as on a full disk.
int runWithFileSizeLimit(const std::string& scene, const std::string& dir, rlim_t limit) {
  return test::waitExit(test::startSlidebeam({"run", scene, "--quiet", "--out", dir}, [limit] {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{limit, limit};
    setrlimit(RLIMIT_FSIZE, &lim);
  }));
}

TEST(RobustnessLanguage, AFullDiskNeverLeavesAnEmptyOrMisleadingRunJson) {
  const std::string model = test::sourcePath("models/benchmarks/cantilever_tip_load.xml");
  const std::string dir = test::tempDir("sb-full");
  ASSERT_EQ(runWithFileSizeLimit(model, dir, RLIM_INFINITY), 0);
  const std::string before = test::slurp(dir + "/run.json");
  const std::size_t rows = test::readCsv(dir + "/sensors.csv").size();
  ASSERT_NE(before.find("\"completed\""), std::string::npos);
  // Not even run.json fits: nothing runs, the earlier outputs stay as they were.
  EXPECT_EQ(runWithFileSizeLimit(model, dir, 100), 1);
  EXPECT_EQ(test::slurp(dir + "/run.json"), before);
  EXPECT_EQ(test::readCsv(dir + "/sensors.csv").size(), rows);
  // run.json fits, a frame does not: the run fails and says so; no torn frame is left.
  EXPECT_EQ(runWithFileSizeLimit(model, dir, 2000), 1);
  EXPECT_NE(test::slurp(dir + "/run.json").find("\"failed\""), std::string::npos);
  for (const auto& f : std::filesystem::directory_iterator(dir))
    if (f.path().extension() == ".vtu") EXPECT_GT(std::filesystem::file_size(f.path()), 2000u) << f.path();
}

// Starts `slidebeam run SCENE --out DIR ARGS...`, waits until run.json says "running"
// plus `delay`, sends SIGINT and returns the exit code.
int interruptWhileRunning(const std::string& scene, const std::string& dir, const std::vector<std::string>& args,
                          std::chrono::milliseconds delay) {
  std::vector<std::string> a{"run", scene, "--out", dir};
  a.insert(a.end(), args.begin(), args.end());
  const pid_t pid = test::startSlidebeam(a);
  const auto t0 = std::chrono::steady_clock::now();
  while (test::slurp(dir + "/run.json").find("\"running\"") == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(delay);
  kill(pid, SIGINT);
  return test::waitExit(pid);
}

TEST(RobustnessLanguage, InterruptedStaticsEndsInterruptedWithItsLastIncrement) {
  const std::string dir = test::tempDir("sb-sigstatic");
  const std::string s =
      beamScene(R"(<pointLoad beam="b" xi="1" F2="-5"/><sensor name="tip" beam="b" xi="1" fields="u2"/>
    <static loadSteps="400000"/>)");
  EXPECT_EQ(interruptWhileRunning(s, dir, {}, std::chrono::milliseconds(300)), 130);
  const std::string json = test::slurp(dir + "/run.json");
  EXPECT_NE(json.find("\"status\": \"interrupted\""), std::string::npos) << json;
  // The last row is a converged increment short of the full load: λ < 1, tip finite.
  const auto c = test::readCsv(dir + "/sensors.csv");
  ASSERT_GE(c.size(), 1u);
  EXPECT_LT(c.col("lambda").back(), 1.0);
  EXPECT_TRUE(std::isfinite(c.col("tip.u2").back()));
}

TEST(RobustnessLanguage, InterruptedEigenAnalysisEndsInterruptedWithoutPartialTables) {
  // The eigensolver runs for seconds at 50 000 elements; the signal comes meanwhile.
  const std::string dir = test::tempDir("sb-sigeigen");
  EXPECT_EQ(interruptWhileRunning(test::sourcePath("models/benchmarks/cantilever_modes.xml"), dir,
                                  {"--set", "n=50000", "--set", "modes=30"}, std::chrono::milliseconds(200)),
            130);
  EXPECT_NE(test::slurp(dir + "/run.json").find("\"status\": \"interrupted\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/modes.csv"));  // no table without its modes
}

}  // namespace
}  // namespace slidebeam
