// SparseAssembler: a pattern built once from declared blocks, slots per block entry,
// arrow blocks and driven (ignored) indices, against a dense assembly of the same blocks.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "core/errors.h"
#include "core/sparse_assembler.h"

namespace slidebeam {
namespace {

Eigen::MatrixXd dense(const CscMatrix& A) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(A.n, A.n);
  for (int j = 0; j < A.n; ++j)
    for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) D(A.rowIdx[k], j) += A.values[k];
  return D;
}

struct Block {
  std::vector<int> idx;
  SparseAssembler::Shape shape;
};

class SparseAssemblerTest : public ::testing::Test {
 protected:
  static constexpr int n = 12;  // unknowns; indices 12..14 stand for driven coordinates
  std::vector<Block> blocks{{{0, 1, 2}, SparseAssembler::Shape::Dense},
                            {{2, 3, 13, 4}, SparseAssembler::Shape::Dense},  // 13: driven, dropped
                            {{5, 6, 7, 10}, SparseAssembler::Shape::Arrow},  // constraint row 10
                            {{1, 5, 14}, SparseAssembler::Shape::Dense},
                            {{8, 9, 11}, SparseAssembler::Shape::Arrow},
                            {{0, 1, 2}, SparseAssembler::Shape::Dense}};  // repeated: values add
  std::mt19937 rng{7};
  std::uniform_real_distribution<double> u{-1.0, 1.0};

  // Adds random local matrices block by block to the sparse matrix and to a dense one.
  Eigen::MatrixXd assemble(SparseAssembler& S, const std::vector<BlockId>& ids) {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
    S.setZero();
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const auto& idx = blocks[b].idx;
      const int m = static_cast<int>(idx.size());
      std::vector<double> local(m * m);
      for (double& v : local) v = u(rng);
      S.add(ids[b], local.data());
      for (int c = 0; c < m; ++c)
        for (int r = 0; r < m; ++r) {
          if (idx[r] >= n || idx[c] >= n) continue;
          const bool arrowInterior = blocks[b].shape == SparseAssembler::Shape::Arrow && r < m - 1 && c < m - 1;
          if (!arrowInterior) D(idx[r], idx[c]) += local[c * m + r];
        }
    }
    return D;
  }
};

TEST_F(SparseAssemblerTest, MatchesDenseAssemblyOverRepeatedAssemblies) {
  SparseAssembler S(n);
  std::vector<BlockId> ids;
  for (const auto& b : blocks) ids.push_back(S.addBlock(b.idx, b.shape));
  S.finalize();
  for (int pass = 0; pass < 3; ++pass) {  // the pattern is reused: setZero, add again
    const Eigen::MatrixXd D = assemble(S, ids);
    EXPECT_LT((dense(S.matrix()) - D).cwiseAbs().maxCoeff(), 1e-15) << "pass " << pass;
  }
}

TEST_F(SparseAssemblerTest, EntriesAddedByPositionAreTheDenseBlocksWithZerosElsewhere) {
  SparseAssembler S(n), T(n);
  const BlockId bs = S.addBlock(blocks[1].idx), bt = T.addBlock(blocks[1].idx);  // {2, 3, 13, 4}: 13 driven
  S.finalize();
  T.finalize();
  const std::vector<int> local = {0 + 4 * 1, 3 + 4 * 3, 2 + 4 * 0, 1 + 4 * 2};  // (0,1), (3,3), (2,0) driven, (1,2)
  const double values[4] = {1.5, -2.0, 7.0, 0.25};
  double block[16] = {0};
  for (int k = 0; k < 4; ++k) block[local[k]] = values[k];
  for (int pass = 0; pass < 2; ++pass) {
    S.addEntries(bs, local, values);
    T.add(bt, block);
  }
  EXPECT_EQ(dense(S.matrix()), dense(T.matrix()));
  EXPECT_EQ(dense(S.matrix())(2, 3), 3.0);  // local (0, 1), twice
  EXPECT_EQ(dense(S.matrix())(4, 4), -4.0);
}

TEST_F(SparseAssemblerTest, PatternHoldsDeclaredEntriesAndTheDiagonalOnly) {
  SparseAssembler S(n);
  for (const auto& b : blocks) S.addBlock(b.idx, b.shape);
  S.finalize();
  const CscMatrix& A = S.matrix();
  int expected = 0;
  Eigen::MatrixXi P = Eigen::MatrixXi::Zero(n, n);
  for (const auto& b : blocks) {
    const int m = static_cast<int>(b.idx.size());
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) {
        if (b.idx[r] >= n || b.idx[c] >= n) continue;
        if (b.shape == SparseAssembler::Shape::Arrow && r < m - 1 && c < m - 1) continue;
        P(b.idx[r], b.idx[c]) = 1;
      }
  }
  for (int i = 0; i < n; ++i) P(i, i) = 1;
  expected = P.sum();
  EXPECT_EQ(static_cast<int>(A.rowIdx.size()), expected);
  for (int j = 0; j < n; ++j)
    for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) {
      EXPECT_EQ(P(A.rowIdx[k], j), 1);
      if (k > A.colPtr[j]) EXPECT_LT(A.rowIdx[k - 1], A.rowIdx[k]);  // sorted rows
    }
  // The arrow block keeps no coordinate-coordinate coupling (5, 6).
  EXPECT_EQ(P(5, 6), 0);
  EXPECT_EQ(P(10, 6), 1);
}

TEST_F(SparseAssemblerTest, BlocksAfterFinalizeArePreconditionErrors) {
  SparseAssembler S(n);
  S.addBlock(blocks[0].idx);
  S.finalize();
  EXPECT_THROW(S.addBlock(blocks[1].idx), PreconditionError);
}

}  // namespace
}  // namespace slidebeam
