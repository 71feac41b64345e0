// tools/campbell.py on a speed sweep of the travelling beam run by `slidebeam study`:
// every run keeps its modes.csv, the diagram is written, and the divergent run is marked.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/support/cli_run.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

TEST(Campbell, SweepOfTheTravellingBeamMarksDivergence) {
  const std::string dir = test::tempDir("sb-campbell"), exe = std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam";
  const std::string study = exe + " study " + test::sourcePath("models/benchmarks/travelling_beam_modes.xml") +
                            " --vary v=0,2,4 --set n=16 --set modes=3 --quiet --out " + dir + "/s > " + dir +
                            "/study.log 2>&1";
  ASSERT_EQ(std::system(study.c_str()), 0) << study;
  for (int run = 0; run < 3; ++run)
    EXPECT_TRUE(std::filesystem::exists(dir + "/s/runs/" + std::to_string(run) + "/modes.csv")) << "run " << run;
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-matplotlib not installed";
  const std::string plot = "/usr/bin/python3 " + test::sourcePath("tools/campbell.py") + " " + dir + "/s v -o " + dir +
                           "/c.png --csv " + dir + "/c.csv > " + dir + "/plot.log 2>&1";
  ASSERT_EQ(std::system(plot.c_str()), 0) << test::slurp(dir + "/plot.log");
  EXPECT_GT(std::filesystem::file_size(dir + "/c.png"), 5000u);
  const auto t = test::readCsv(dir + "/c.csv");
  const auto v = t.col("v"), stable = t.col("stable"), real = t.col("real");
  int divergent = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (stable[i] == 0) {
      ++divergent;
      EXPECT_EQ(v[i], 4.0) << "only v = 4 > v_c = pi diverges";
      EXPECT_GT(real[i], 0.0);
    }
  }
  EXPECT_EQ(divergent, 1) << "one growing eigenvalue of the divergent pair";
}

}  // namespace
}  // namespace slidebeam
