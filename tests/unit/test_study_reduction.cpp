// Reductions and plans of `slidebeam study` on synthetic data with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "apps/study/plan.h"
#include "apps/study/reduction.h"
#include "core/errors.h"
#include "tests/support/model_run.h"

namespace slidebeam::study {
namespace {

class ReductionTest : public ::testing::Test {
 protected:
  // t = 0, 1, 2, 3; a = (1, -4, 2, NaN); b = (0, 1, 2, 3).
  ReductionTest() : table({"a.u2", "b.x"}) {
    const double nan = std::nan("");
    table.addRow(0, {1, 0});
    table.addRow(1, {-4, 1});
    table.addRow(2, {2, 2});
    table.addRow(3, {nan, 3});
  }
  double eval(const std::string& e) { return Reduction("r", e, table.columns()).evaluate(table); }
  std::string error(const std::string& e) {
    try {
      Reduction("r", e, table.columns());
    } catch (const InputError& x) {
      return x.what();
    }
    return "";
  }
  SensorTable table;
};

TEST_F(ReductionTest, ReducingFunctionsSkipEmptyCells) {
  EXPECT_EQ(eval("max(a.u2)"), 2);
  EXPECT_EQ(eval("min(a.u2)"), -4);
  EXPECT_EQ(eval("max(abs(a.u2))"), 4);
  EXPECT_EQ(eval("first(a.u2)"), 1);
  EXPECT_EQ(eval("last(a.u2)"), 2);  // the empty last cell is skipped
  EXPECT_EQ(eval("last(b.x)"), 3);
  EXPECT_DOUBLE_EQ(eval("mean(b.x)"), 1.5);
  EXPECT_DOUBLE_EQ(eval("rms(b.x)"), std::sqrt(14.0 / 4));
}

TEST_F(ReductionTest, AtInterpolatesInTime) {
  EXPECT_DOUBLE_EQ(eval("at(1.5, b.x)"), 1.5);
  EXPECT_DOUBLE_EQ(eval("at(0.25, a.u2)"), 1 - 0.25 * 5);
  EXPECT_TRUE(std::isnan(eval("at(7, b.x)")));  // outside the run
}

TEST_F(ReductionTest, ArithmeticIsElementwiseWithBroadcasting) {
  EXPECT_DOUBLE_EQ(eval("max(a.u2 * b.x) / 2 + 1"), 3);          // max(0, -4, 4) / 2 + 1
  EXPECT_DOUBLE_EQ(eval("max(abs(a.u2)) / max(b.x)"), 4.0 / 3);  // a ratio of reductions
  EXPECT_DOUBLE_EQ(eval("-min(a.u2)^2"), -16);
  EXPECT_DOUBLE_EQ(eval("last(t)"), 3);
  EXPECT_DOUBLE_EQ(eval("max(sqrt(b.x))"), std::sqrt(3.0));
}

TEST_F(ReductionTest, BadExpressionsNameTheExpressionAndTheProblem) {
  EXPECT_NE(error("max(a.u3)").find("no sensor column 'a.u3' (did you mean 'a.u2'?)"), std::string::npos);
  EXPECT_NE(error("max(a.u3)").find("--reduce r=max(a.u3)"), std::string::npos);
  EXPECT_NE(error("abs(a.u2)").find("time series"), std::string::npos);
  EXPECT_NE(error("max(a.u2").find("missing ')'"), std::string::npos);
  EXPECT_NE(error("maximum(a.u2)").find("unknown function maximum()"), std::string::npos);
  EXPECT_NE(error("at(b.x, a.u2)").find("time of at()"), std::string::npos);
  EXPECT_NE(error("max(a.u2) +").find("ends too early"), std::string::npos);
}

TEST(StudyPlan, GridsListsAndTheirProductLastAxisFastest) {
  const Plan p = makePlan({"v=1:2:0.5", "n=8,16"}, 0, 1);
  ASSERT_EQ(p.names, (std::vector<std::string>{"v", "n"}));
  ASSERT_EQ(p.values.size(), 6u);
  EXPECT_EQ(p.values[0], (std::vector<std::string>{"1", "8"}));
  EXPECT_EQ(p.values[1], (std::vector<std::string>{"1", "16"}));
  EXPECT_EQ(p.values[5], (std::vector<std::string>{"2", "16"}));
  EXPECT_EQ(makePlan({"v=5:60:0.5"}, 0, 1).values.size(), 111u);  // the end is included
}

TEST(StudyPlan, TablesAndSeededRandomSamples) {
  const std::string csv = test::tempDir("sb-plan") + "/sets.csv";
  std::ofstream(csv) << "v,n\n10,8\n20,16\n";
  const Plan t = makePlan({"@" + csv, "k=1,2"}, 0, 1);
  ASSERT_EQ(t.values.size(), 4u);
  EXPECT_EQ(t.values[3], (std::vector<std::string>{"20", "16", "2"}));
  const Plan a = makePlan({"v=random(5,60)"}, 10, 42), b = makePlan({"v=random(5,60)"}, 10, 42);
  ASSERT_EQ(a.values.size(), 10u);
  EXPECT_EQ(a.values, b.values);  // reproducible
  for (const auto& r : a.values) {
    const double v = std::stod(r[0]);
    EXPECT_GE(v, 5);
    EXPECT_LE(v, 60);
  }
  EXPECT_NE(makePlan({"v=random(5,60)"}, 10, 43).values, a.values);
}

TEST(StudyPlan, MalformedSpecsAreInputErrors) {
  EXPECT_THROW(makePlan({"v"}, 0, 1), InputError);
  EXPECT_THROW(makePlan({"v=1:0:1"}, 0, 1), InputError);
  EXPECT_THROW(makePlan({"v=1:2"}, 0, 1), InputError);
  EXPECT_THROW(makePlan({"v=1,,2"}, 0, 1), InputError);
  EXPECT_THROW(makePlan({"v=1,2", "v=3"}, 0, 1), InputError);
  EXPECT_THROW(makePlan({"v=random(1,2)"}, 0, 1), InputError);  // needs --samples
  EXPECT_THROW(makePlan({"v=0:1e9:1e-3"}, 0, 1), InputError);   // too many runs
}

}  // namespace
}  // namespace slidebeam::study
