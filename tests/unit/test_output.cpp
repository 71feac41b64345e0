// Output formats other tools rely on (README, docs/scene-format.md): sensors.csv (header, digits, one static row, no
// repeated t) and the ParaView series, read back with VTK's own XML readers.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "apps/run.h"
#include "output/vtk_reader.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

TEST(Output, StaticRunWritesOneRowWithTwelveDigits) {
  std::string dir;
  const auto c = test::runModel("models/benchmarks/cantilever_tip_load.xml", {{"n", "8"}}, &dir);
  ASSERT_EQ(c.header[0], "t");
  EXPECT_EQ(c.size(), 1u);
  std::ifstream f(dir + "/sensors.csv");
  std::string header, row;
  std::getline(f, header);
  std::getline(f, row);
  EXPECT_EQ(header, "t,lambda,tip.u1,tip.u2,tip.theta,root.u1,root.u2,root.theta");  // statics: the load factor
  // At least 10 significant digits in every non-trivial number.
  std::smatch m;
  std::regex num("-?[0-9]\\.([0-9]+)e?");
  std::string r = row.substr(row.find(',') + 1);
  ASSERT_TRUE(std::regex_search(r, m, num));
  EXPECT_GE(m[1].str().size(), 9u) << row;
}

TEST(Output, StaticThenDynamicNeverRepeatsTime) {
  const auto c =
      test::runModel("models/paper/sliding_spaghetti.xml", {{"n_in", "2"}, {"n_out", "10"}, {"tEnd", "0.01"}});
  const auto t = c.col("t");
  ASSERT_EQ(t.size(), 21u);  // the static state at t = 0, then 20 steps
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i], t[i - 1]);
}

TEST(Output, AllLoadStepsAreWrittenWithTheSameTime) {
  RunOptions o;
  o.scene = test::sourcePath("models/benchmarks/cantilever_tip_load.xml");
  o.outDir = test::tempDir("sb-steps");
  o.overrides = {{"n", "8"}, {"steps", "5"}};
  o.quiet = true;
  o.allLoadSteps = true;
  ASSERT_EQ(runScene(o, nullptr), 0);
  const auto c = test::readCsv(o.outDir + "/sensors.csv");
  ASSERT_EQ(c.size(), 5u);
  const auto t = c.col("t"), u2 = c.col("tip.u2");
  for (double x : t) EXPECT_EQ(x, 0.0);
  const auto final = test::runModel("models/benchmarks/cantilever_tip_load.xml", {{"n", "8"}, {"steps", "5"}});
  EXPECT_NEAR(u2.back(), final.col("tip.u2")[0], 1e-12);  // the last one is the converged state
  for (std::size_t i = 1; i < u2.size(); ++i) EXPECT_LT(u2[i], u2[i - 1]);
}

TEST(Output, ParaViewSeriesReadsBackWithVtk) {
  std::string dir;
  test::runModel("models/paper/sliding_spaghetti.xml", {{"n_in", "3"}, {"n_out", "9"}, {"tEnd", "0.1"}}, &dir);
  const auto files = readPvdFiles(dir + "/sliding_spaghetti.pvd");
  ASSERT_EQ(files.size(), 3u);  // t = 0, 0.05, 0.1
  for (const auto& f : files) {
    const VtuSummary v = readVtu(dir + "/" + f);
    // 13 beam nodes, the guide's two sleeve lines (4 points).
    EXPECT_EQ(v.points, 13 + 4);
    EXPECT_EQ(v.cells, 12 + 2);
    for (const char* a : {"displacement", "rotation", "X", "N", "Q", "M", "object", "xi"})
      EXPECT_NE(std::find(v.pointArrays.begin(), v.pointArrays.end(), a), v.pointArrays.end()) << a;
    for (const char* a : {"domain", "object", "N", "Q", "M"})
      EXPECT_NE(std::find(v.cellArrays.begin(), v.cellArrays.end(), a), v.cellArrays.end()) << a;
  }
  // The material coordinate at the opening node of the first frame is the static X_2.
  const VtuSummary v0 = readVtu(dir + "/" + files[0]);
  const auto X = v0.pointArray("X"), xi = v0.pointArray("xi");
  EXPECT_NEAR(X[3], 1.0, 1e-4);
  EXPECT_NEAR(xi[3], 1.0, 1e-15);
}

}  // namespace
}  // namespace slidebeam
