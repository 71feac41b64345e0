// The <eigen> analysis as a user meets it from the command line: attribute errors with
// file, line and attribute (exit 2), a shift on a rigid-body mode (exit 3 with advice),
// a complete output directory, and a free-free beam solved with a shift.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/cli_run.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

std::string freeBeam(const std::string& eigen) {
  return "<scene name=\"free\">\n"
         "  <beam name=\"b\" start=\"0 0\" end=\"1 0\" elements=\"32\" EA=\"1e6\" GA=\"1e6\" EI=\"1\" rhoA=\"1\" "
         "rhoI=\"1e-6\"/>\n  " +
         eigen + "\n</scene>\n";
}

TEST(EigenInput, AttributeErrorsNameFileLineAndAttribute) {
  struct Case {
    const char* tag;
    const char* attribute;
  };
  for (const Case& c :
       {Case{"<eigen modes=\"0\"/>", "modes"}, Case{"<eigen shift=\"-1\" frequency=\"2\"/>", "frequency"},
        Case{"<eigen frequency=\"-2\"/>", "frequency"}, Case{"<eigen method=\"lanczos\"/>", "method"},
        Case{"<eigen about=\"later\"/>", "about"}, Case{"<eigen tol=\"0.5\"/>", "tol"},
        Case{"<eigen amplitude=\"-1\"/>", "amplitude"}, Case{"<eigen modes=\"3\" nmodes=\"4\"/>", "nmodes"},
        Case{"<eigen><x/></eigen>", ""}}) {
    const auto r = test::runCli(test::writeScene(freeBeam(c.tag), "eigen.xml"));
    EXPECT_EQ(r.code, 2) << c.tag << ": " << r.err;
    EXPECT_NE(r.err.find("eigen.xml:3:"), std::string::npos) << c.tag << ": " << r.err;
    if (*c.attribute) {
      EXPECT_NE(r.err.find(c.attribute), std::string::npos) << c.tag << ": " << r.err;
    }
  }
}

TEST(EigenInput, RigidBodyModeOnTheShiftIsANumericalErrorWithAdvice) {
  const auto r = test::runCli(test::writeScene(freeBeam("<eigen modes=\"4\"/>"), "free.xml"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shift"), std::string::npos) << r.err;
  EXPECT_NE(r.runJson.find("\"failed\""), std::string::npos) << r.runJson;
  EXPECT_FALSE(std::filesystem::exists(r.dir + "/modes.csv")) << "no modes.csv that looks complete";
}

TEST(EigenInput, FreeBeamWithAShiftHasThreeRigidBodyModes) {
  const auto r = test::runCli(test::writeScene(freeBeam("<eigen modes=\"5\" shift=\"-0.5\"/>"), "free.xml"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto modes = test::readCsv(r.dir + "/modes.csv");
  ASSERT_EQ(modes.size(), 5u);
  const auto omega = modes.col("omega"), real = modes.col("real");
  for (int k = 0; k < 3; ++k) EXPECT_EQ(std::hypot(omega[k], real[k]), 0.0) << "rigid-body mode " << k + 1;
  // Free-free Euler-Bernoulli: (βL)² = 22.373 for the first flexible mode (EI = ρA = L = 1);
  // at 32 elements within 3e-3 (the cantilever's mode 2, βL = 4.69, is 2.4e-3 high at 32
  // elements, test_modes_cantilever.cpp).
  EXPECT_GT(omega[3], 22.373);
  EXPECT_LT(omega[3], 22.373 * (1 + 3e-3));
  for (int k = 1; k <= 5; ++k)
    EXPECT_TRUE(std::filesystem::exists(r.dir + "/free_mode" + std::to_string(k) + ".pvd")) << "mode " << k;
}

}  // namespace
}  // namespace slidebeam
