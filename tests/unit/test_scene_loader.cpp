// Scene loader: every error class names file, line, tag, object and attribute, with a
// suggestion where one helps; parameters and --set overrides.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "tests/support/model_run.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

using test::sceneError;

std::string wrap(const std::string& body) {
  return "<scene>\n<parameter name=\"n\" value=\"4\"/>\n" + body + "\n<static/>\n</scene>";
}
const std::string kBeam =
    R"(<beam name="b" start="0 0" end="1 0" elements="n" EA="1e4" GA="1e4" EI="1" rhoA="1" rhoI="1e-3"/>)";

void expectError(const std::string& xml, const std::vector<std::string>& parts, const Overrides& o = {}) {
  const std::string e = sceneError(xml, o);
  ASSERT_FALSE(e.empty()) << "no error for:\n" << xml;
  for (const auto& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "missing '" << p << "' in: " << e;
}

TEST(SceneLoader, MalformedXml) { expectError("<scene>\n<beam name=\"b\"\n</scene>", {"test.xml:", "malformed XML"}); }

TEST(SceneLoader, UnknownTagWithSuggestion) {
  expectError(wrap("<slidingbeam name=\"x\"/>"),
              {"test.xml:3:", "unknown element <slidingbeam>", "did you mean <slidingBeam>"});
}

TEST(SceneLoader, UnknownAttributeWithSuggestion) {
  expectError(
      wrap(R"(<beam name="b" start="0 0" end="1 0" elements="4" sweeep="1" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
      {"test.xml:3: <beam> 'b': attribute 'sweeep': unknown attribute", "did you mean 'sweep'"});
  // A misspelt required attribute is pointed at from the missing one.
  expectError(
      wrap(R"(<beam name="b" start="0 0" end="1 0" elemnts="4" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
      {"test.xml:3: <beam> 'b': attribute 'elements': required attribute is missing", "is 'elemnts' a misspelling"});
}

TEST(SceneLoader, MissingRequiredAttribute) {
  expectError(wrap(R"(<beam name="b" start="0 0" elements="4" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
              {"test.xml:3: <beam> 'b': attribute 'end': required attribute is missing"});
}

TEST(SceneLoader, BadNumber) {
  expectError(wrap(R"(<beam name="b" start="0 0" end="1 0" elements="4" EA="1e4x" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
              {"test.xml:3: <beam> 'b': attribute 'EA'"});
}

TEST(SceneLoader, UnknownParameterInExpression) {
  expectError(wrap(R"(<beam name="b" start="0 0" end="1 0" elements="m" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
              {"test.xml:3:", "attribute 'elements'", "unknown name 'm'"});
}

TEST(SceneLoader, NonFiniteAndNonPositiveValues) {
  expectError(wrap(R"(<beam name="b" start="0 0" end="1 0" elements="4" EA="1/0" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
              {"test.xml:3:", "attribute 'EA'", "not finite"});
  expectError(wrap(R"(<beam name="b" start="0 0" end="1 0" elements="4" EA="-3" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
              {"test.xml:3:", "attribute 'EA'", "must be positive"});
  expectError(wrap(R"(<beam name="b" start="0 0" end="1 0" elements="0" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
              {"test.xml:3:", "attribute 'elements'", "at least 1"});
  expectError(wrap(R"(<beam name="b" start="0 0" end="1 0" elements="2.5" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/>)"),
              {"attribute 'elements'", "integer"});
}

TEST(SceneLoader, UndefinedAndWrongKindOfReference) {
  expectError(wrap(kBeam + "\n<fix beam=\"bb\" xi=\"0\" coordinates=\"u1\"/>"),
              {"test.xml:4: <fix>: attribute 'beam': no object named 'bb'", "did you mean 'b'"});
  expectError(wrap(kBeam + "\n<section beam=\"b\" at=\"x.end\" x=\"1\"/>"),
              {"test.xml:4:", "'b' is a beam, not a slidingBeam"});
}

TEST(SceneLoader, DuplicateNames) {
  expectError(wrap(kBeam + "\n" + kBeam), {"test.xml:4: <beam> 'b': attribute 'name'", "already used"});
  expectError("<scene><parameter name=\"a\" value=\"1\"/><parameter name=\"a\" value=\"2\"/><static/></scene>",
              {"parameter 'a' is defined twice"});
}

TEST(SceneLoader, UnknownOverrideIsAnError) {
  expectError(wrap(kBeam), {"--set nn=3", "no parameter 'nn'", "did you mean 'n'"}, {{"nn", "3"}});
}

TEST(SceneLoader, OverridesReplaceParameterValues) {
  Scene s = test::sceneFromText(wrap(kBeam), {{"n", "2*5"}});
  EXPECT_EQ(s.params.get("n"), 10.0);
  EXPECT_EQ(s.model.system().dofs().nFree(), 3 * 11);
}

TEST(SceneLoader, SlidingBeamDomainErrors) {
  const std::string sec = R"(EA="1" GA="1" EI="1" rhoA="1" rhoI="1")";
  expectError(
      wrap("<slidingBeam name=\"s\" " + sec + "><domain name=\"a\" length=\"0\" elements=\"2\"/></slidingBeam>"),
      {"test.xml:3:", "<domain>", "attribute 'length'", "must be positive"});
  expectError(wrap("<slidingBeam name=\"s\" " + sec + "><domain name=\"a\" length=\"1\" elements=\"2\" X0=\"0\"/>" +
                   "<domain name=\"b\" length=\"1\" elements=\"2\" X0=\"-1\"/></slidingBeam>"),
              {"test.xml:3: <slidingBeam> 's'", "X0 must increase"});
  expectError(wrap("<slidingBeam name=\"s\" " + sec + "><domain name=\"a\" length=\"1\" elements=\"2\"/>" +
                   "<domain name=\"b\" length=\"1\" elements=\"2\"/></slidingBeam>\n" +
                   "<prismaticGuide beam=\"s\" domain=\"c\" opening=\"1 0\"/>"),
              {"test.xml:4:", "attribute 'domain'", "no domain 'c'"});
  // Domain lengths that do not add up to the stated total length.
  expectError(wrap("<slidingBeam name=\"s\" length=\"4\" " + sec + "><domain name=\"a\" length=\"1\" elements=\"2\"/>" +
                   "<domain name=\"b\" length=\"2\" elements=\"2\"/></slidingBeam>"),
              {"test.xml:3: <slidingBeam> 's': attribute 'length'", "add up to 3"});
  // A guide on a domain that is not at an end of the beam.
  expectError(wrap("<slidingBeam name=\"s\" " + sec + "><domain name=\"a\" length=\"1\" elements=\"2\"/>" +
                   "<domain name=\"m\" length=\"1\" elements=\"2\"/><domain name=\"b\" length=\"1\" "
                   "elements=\"2\"/></slidingBeam>\n" +
                   "<prismaticGuide name=\"g\" beam=\"s\" domain=\"m\" opening=\"2 0\"/>"),
              {"test.xml:4: <prismaticGuide> 'g'", "must be the first or the last domain"});
  // A spatially fixed section at an outer boundary.
  expectError(wrap("<slidingBeam name=\"s\" " + sec + "><domain name=\"a\" length=\"1\" elements=\"2\"/>" +
                   "<domain name=\"b\" length=\"1\" elements=\"2\"/></slidingBeam>\n" +
                   "<section beam=\"s\" at=\"b.end\" x=\"2\"/>"),
              {"test.xml:4: <section>", "outer boundary", "depend on the deformation"});
}

TEST(SceneLoader, ExpressionErrorsInTimeFunctions) {
  expectError(wrap(kBeam + "\n<pointLoad beam=\"b\" xi=\"1\" F2=\"1\" scale=\"sin(t\"/>"),
              {"test.xml:4:", "attribute 'scale'"});
  expectError(wrap(kBeam + "\n<pointLoad beam=\"b\" xi=\"1\" F2=\"1\" scale=\"sin(tt)\"/>"),
              {"test.xml:4:", "unknown name 'tt'"});
}

TEST(SceneLoader, PointOutsideTheBeam) {
  expectError(wrap(kBeam + "\n<pointLoad beam=\"b\" xi=\"1.5\" F2=\"1\"/>"),
              {"test.xml:4:", "attribute 'xi'", "outside the beam"});
  expectError(wrap(kBeam + "\n<fix beam=\"b\" xi=\"0.3\" coordinates=\"u1\"/>"), {"test.xml:4:", "not a node"});
}

TEST(SceneLoader, SceneWithoutAnalysis) {
  expectError(
      R"(<scene><beam name="b" start="0 0" end="1 0" elements="2" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/></scene>)",
      {"no analysis"});
}

// The program maps the error classes to exit codes and writes the message on stderr.
TEST(SceneLoader, ProgramExitCodes) {
  const std::string dir = test::tempDir("sb-cli");
  const std::string bad = dir + "/bad.xml";
  std::ofstream(bad) << wrap(
      R"(<beam name="b" start="0 0" end="1 0" elemnts="4" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/>)");
  const std::string exe = std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam";
  auto status = [&](const std::string& args) {
    const int s = std::system((exe + " " + args + " > " + dir + "/out.txt 2> " + dir + "/err.txt").c_str());
    return WEXITSTATUS(s);
  };
  EXPECT_EQ(status("check " + bad), 2);
  std::ifstream err(dir + "/err.txt");
  std::string msg((std::istreambuf_iterator<char>(err)), {});
  EXPECT_NE(msg.find("bad.xml:3: <beam> 'b': attribute 'elements': required attribute is missing"), std::string::npos)
      << msg;
  EXPECT_EQ(status("run " + bad + " --quiet --out " + dir + "/o"), 2);
  EXPECT_EQ(status("run " + dir + "/missing.xml"), 2);
  EXPECT_EQ(status("check " + test::sourcePath("models/paper/sliding_spaghetti.xml")), 0);
  EXPECT_EQ(status("run " + test::sourcePath("models/benchmarks/cantilever_tip_load.xml") +
                   " --set n=4 --out /proc/forbidden"),
            2);
  EXPECT_EQ(
      status("run " + test::sourcePath("models/benchmarks/cantilever_tip_load.xml") + " --set q=4 --out " + dir + "/o"),
      2);
}

TEST(SceneLoader, GuideOverAWholeBeamIsRejectedAtItsTag) {
  // Its opening would be an outer boundary, which cannot depend on the deformation.
  const std::string e = test::sceneError(R"(<scene>
    <slidingBeam name="b" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"><domain name="a" length="1" elements="2"/></slidingBeam>
    <prismaticGuide name="g" beam="b" domain="a" opening="1 0"/><static/></scene>)");
  EXPECT_NE(e.find("test.xml:3: <prismaticGuide> 'g'"), std::string::npos) << e;
}

}  // namespace
}  // namespace slidebeam
