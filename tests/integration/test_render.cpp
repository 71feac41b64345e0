// tools/render.py renders a written series with ParaView's pvbatch (when present).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

bool have(const char* exe) {
  return std::system((std::string("command -v ") + exe + " > /dev/null 2>&1").c_str()) == 0;
}

TEST(Render, PvbatchRendersFrameAndOverlayToPng) {
  if (!have("pvbatch") || !have("xvfb-run")) GTEST_SKIP() << "pvbatch or xvfb-run not installed";
  std::string dir;
  test::runModel("models/paper/sliding_spaghetti.xml", {{"n_in", "3"}, {"n_out", "9"}, {"tEnd", "0.2"}}, &dir);
  const std::string pvd = dir + "/sliding_spaghetti.pvd", script = test::sourcePath("tools/render.py");
  for (const std::string& mode : {std::string("--frame 0 --color N"), std::string("--overlay --every 2")}) {
    const std::string png = dir + "/r" + std::to_string(mode.size()) + ".png";
    const std::string cmd =
        "xvfb-run -a pvbatch " + script + " " + pvd + " " + mode + " -o " + png + " > " + dir + "/render.log 2>&1";
    // xvfb-run -a occasionally loses the race for a free display: one retry.
    if (std::system(cmd.c_str()) != 0) {
      ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    }
    ASSERT_TRUE(std::filesystem::exists(png));
    EXPECT_GT(std::filesystem::file_size(png), 2000u);
  }
}

}  // namespace
}  // namespace slidebeam
