// ChainLayout (core/chain_layout.h): the contiguous gathers of a node chain must read
// exactly what the indexed ones do, its scatters add the same values (a group's summed per
// node first: the same to rounding), and only chains may take them.
#include "core/chain_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace slidebeam {
namespace {

using Layout = ChainLayout<8>;

// A sliding beam's index arrays: 13 elements on nodes 0…13 (coordinates 0…41), two
// domains (elements 0…5 and 6…12, boundaries at 42, 43, 44), node 9's coordinate u2
// prescribed (its index moved among the driven ones, 50).
class ChainedBeam : public ::testing::Test {
 protected:
  void SetUp() override {
    idx.resize(13);
    for (int e = 0; e < 13; ++e) {
      for (int c = 0; c < 6; ++c) idx[e][c] = 3 * e + c;
      const int d = e < 6 ? 0 : 1;
      idx[e][6] = 43 + d;
      idx[e][7] = 42 + d;
    }
    idx[8][4] = 50;  // node 9 is element 8's b-end and element 9's a-end
    idx[9][1] = 50;
    layout.build(idx);
    v.resize(51);
    for (int i = 0; i < 51; ++i) v[i] = 1.0 + 0.37 * i - 0.011 * i * i;
  }
  std::vector<Layout::Indices> idx;
  Layout layout;
  std::vector<double> v;
};

TEST_F(ChainedBeam, OnlyGroupsInsideOneDomainOnAnUnbrokenChainAreChained) {
  EXPECT_TRUE(layout.chainedGroup(0));   // elements 0…3: domain 0
  EXPECT_FALSE(layout.chainedGroup(4));  // elements 4…7: the domain boundary
  EXPECT_FALSE(layout.chainedGroup(8));  // elements 8…11: node 9 prescribed
}

TEST_F(ChainedBeam, GathersReadWhatTheIndicesSay) {
  for (int e0 = 0; e0 + 4 <= 13; e0 += 4) {
    Pack4 fast[8], indexed[8];
    layout.gather(e0, v.data(), &idx[e0], fast);
    Layout::gatherAny(v.data(), &idx[e0], indexed);
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(fast[j][i], v[idx[e0 + i][j]]) << "element " << e0 + i << " entry " << j;
        EXPECT_EQ(indexed[j][i], v[idx[e0 + i][j]]);
      }
  }
}

TEST_F(ChainedBeam, ScattersAddTheSameValuesInTheSameOrder) {
  for (bool magnitudes : {false, true}) {
    std::vector<double> fast(51, 0.0), indexed(51, 0.0);
    for (int e = 0; e < 13; ++e) {
      double re[8];
      for (int j = 0; j < 8; ++j) re[j] = std::sin(1.0 + e + 0.1 * j) * 1e3;
      layout.scatter(e, idx[e], re, fast.data(), magnitudes);
      for (int j = 0; j < 8; ++j) indexed[idx[e][j]] += magnitudes ? std::abs(re[j]) : re[j];
    }
    for (int i = 0; i < 51; ++i) EXPECT_EQ(fast[i], indexed[i]) << "entry " << i;  // bit for bit
    EXPECT_NE(fast[50], 0.0);                                                      // the prescribed entry
  }
}

TEST_F(ChainedBeam, AGroupScatterAddsWhatTheElementsDoToRounding) {
  // Per node a group adds its two elements' shares (four at a boundary) in one sum; against
  // the element-by-element additions only the order of rounding differs. Either order of a
  // sum of m terms is within (m − 1) ε Σ|terms| of the exact sum, so the two agree to
  // 2 (m − 1) ε Σ|terms| (m = 13 at the boundary that all 13 elements share).
  for (bool magnitudes : {false, true}) {
    std::vector<double> re(13 * 8), grouped(51, 0.0), single(51, 0.0), size(51, 0.0), terms(51, 0.0);
    for (int e = 0; e < 13; ++e)
      for (int j = 0; j < 8; ++j) re[8 * e + j] = std::sin(1.0 + e + 0.1 * j) * 1e3;
    int e = 0;
    for (; e + 4 <= 13; e += 4) {
      double lanes[32];  // lane-major, as Pack4::toLanes writes the kernels' results
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 8; ++j) lanes[4 * j + i] = re[8 * (e + i) + j];
      layout.scatterGroup(e, &idx[e], lanes, grouped.data(), magnitudes);
    }
    for (; e < 13; ++e) layout.scatter(e, idx[e], &re[8 * e], grouped.data(), magnitudes);
    for (e = 0; e < 13; ++e) {
      layout.scatter(e, idx[e], &re[8 * e], single.data(), magnitudes);
      for (int j = 0; j < 8; ++j) {
        size[idx[e][j]] += std::abs(re[8 * e + j]);
        terms[idx[e][j]] += 1;
      }
    }
    const double eps = std::numeric_limits<double>::epsilon();
    for (int i = 0; i < 51; ++i)
      EXPECT_NEAR(grouped[i], single[i], 2 * std::max(terms[i] - 1, 0.0) * eps * size[i])
          << "entry " << i << (magnitudes ? " (magnitudes)" : "");
    EXPECT_NE(grouped[3], 0.0);   // node 1, shared inside the chained group 0…3
    EXPECT_NE(grouped[42], 0.0);  // the boundary the group shares
    EXPECT_NE(grouped[50], 0.0);  // the prescribed entry, from the group that is not chained
  }
}

TEST(ChainLayout, AMeshWithFewerThanFourElementsHasNoGroups) {
  std::vector<ChainLayout<6>::Indices> idx(3);
  for (int e = 0; e < 3; ++e) std::iota(idx[e].begin(), idx[e].end(), 3 * e);
  ChainLayout<6> layout;
  layout.build(idx);
  std::vector<double> r(12, 0.0);
  const double re[6] = {1, 2, 3, 4, 5, 6};
  for (int e = 0; e < 3; ++e) layout.scatter(e, idx[e], re, r.data(), /*magnitudes=*/false);
  EXPECT_EQ(r[3], 4.0 + 1.0);  // node 1: element 0's b-end, element 1's a-end
  EXPECT_EQ(r[11], 6.0);
}

}  // namespace
}  // namespace slidebeam
