// DofMap: free, driven and multiplier coordinates in the unified layout
// [ free Q | λ | driven Q ] (docs/theory.md §T-7.1), labels and misuse.
#include <gtest/gtest.h>

#include "core/coordinate_owner.h"
#include "core/dof_map.h"
#include "core/errors.h"

namespace slidebeam {
namespace {

struct Owner final : CoordinateOwner {
  std::string coordinateLabel(int i) const override { return "owner coordinate " + std::to_string(i); }
  std::string multiplierLabel(int i) const override { return "owner multiplier " + std::to_string(i); }
};

class DofMapTest : public ::testing::Test {
 protected:
  DofMap d;
  Owner a, b;
  TimeFunctionPtr zero = std::make_shared<ConstantFunction>(0.0);
};

TEST_F(DofMapTest, UnifiedLayoutPutsFreeThenMultipliersThenDriven) {
  const CoordId qa = d.addCoordinates(3, &a);  // local 0..2
  const MultId la = d.addMultipliers(2, &a);
  const CoordId qb = d.addCoordinates(2, &b);
  d.drive(qa + 1, zero, "test");
  d.drive(qb, zero, "test");
  d.finalize();
  EXPECT_EQ(d.nFree(), 3);
  EXPECT_EQ(d.nMult(), 2);
  EXPECT_EQ(d.nDriven(), 2);
  EXPECT_EQ(d.nUnknowns(), 5);
  EXPECT_EQ(d.size(), 7);
  // Free coordinates keep their creation order.
  EXPECT_EQ(d.index(qa), 0);
  EXPECT_EQ(d.index(qa + 2), 1);
  EXPECT_EQ(d.index(qb + 1), 2);
  EXPECT_EQ(d.multIndex(la), 3);
  EXPECT_EQ(d.multIndex(la + 1), 4);
  EXPECT_EQ(d.index(qa + 1), 5);
  EXPECT_EQ(d.index(qb), 6);
  EXPECT_TRUE(d.isMultiplierIndex(3));
  EXPECT_FALSE(d.isMultiplierIndex(2));
  EXPECT_FALSE(d.isMultiplierIndex(5));
  ASSERT_EQ(d.driven().size(), 2u);
  EXPECT_EQ(d.driven()[0].index, 5);
}

TEST_F(DofMapTest, LocalNumberingContinuesAcrossCallsAndLabelsNameTheOwner) {
  const CoordId q0 = d.addCoordinates(2, &a);
  const CoordId q1 = d.addCoordinates(1, &a);
  d.addMultipliers(1, &b);
  d.finalize();
  EXPECT_EQ(d.label(d.index(q0 + 1)), "owner coordinate 1");
  EXPECT_EQ(d.label(d.index(q1)), "owner coordinate 2");
  EXPECT_EQ(d.label(3), "owner multiplier 0");
  EXPECT_EQ(d.label(99), "index 99");
}

TEST_F(DofMapTest, DrivingTwiceIsAnInputErrorNamingBoth) {
  const CoordId q = d.addCoordinates(1, &a);
  d.drive(q, zero, "fix 'first'");
  try {
    d.drive(q, zero, "fix 'second'");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("fix 'second'"), std::string::npos) << m;
    EXPECT_NE(m.find("fix 'first'"), std::string::npos) << m;
  }
}

TEST_F(DofMapTest, RatesFromConstraintsListOnlyFreeCoordinates) {
  const CoordId q = d.addCoordinates(3, &a);
  d.setRateFromConstraints(q);
  d.setRateFromConstraints(q + 2);
  d.drive(q + 2, zero, "test");
  d.finalize();
  EXPECT_EQ(d.rateFromConstraints(), std::vector<int>{d.index(q)});
}

TEST_F(DofMapTest, ChangesAfterFinalizeArePreconditionErrors) {
  d.addCoordinates(1, &a);
  d.finalize();
  EXPECT_THROW(d.addCoordinates(1, &a), PreconditionError);
  EXPECT_THROW(d.addMultipliers(1, &a), PreconditionError);
  EXPECT_THROW(d.finalize(), PreconditionError);
}

}  // namespace
}  // namespace slidebeam
