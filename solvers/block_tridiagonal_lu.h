// LU of a block-tridiagonal matrix whose blocks are the levels of a breadth-first
// search (docs/theory.md §T-7.3, (T-58)): the interior of a beam chain's iteration
// matrix, a node's coordinates and the multipliers attached to them in one level.
//
//   D_0 = A_00,   D_k = A_kk − A_k,k−1 G_k−1,   G_k = D_k⁻¹ A_k,k+1,   F_k = D_k⁻¹ A_k,k−1,
//
// with partial pivoting inside each D_k (its LU is stored; F_k and G_k are solved through
// it, never with an inverted block) and none across levels. A solve is
// w_k = D_k⁻¹ b_k − F_k w_k−1 forwards and x_k = w_k − G_k x_k+1 backwards: dense products
// of a few numbers each, no index arrays.
#pragma once
#include <vector>

namespace slidebeam {

class BlockTridiagonalLU {
 public:
  /// The largest level solve() takes (its per-level work array).
  static constexpr int kMaxLevelSize = 64;
  /// The unknowns are numbered level by level; `sizes[k]` > 0 is the size of level k.
  /// Entries may couple a level only to itself and its two neighbours.
  void setLevels(const std::vector<int>& sizes);
  int levels() const { return static_cast<int>(sizes_.size()); }
  int maxLevelSize() const { return maxSize_; }
  /// Position in values() of entry (i, j) of the matrix; −1 if |level(i) − level(j)| > 1.
  int offsetOf(int i, int j) const;
  /// The matrix entries, to be filled through offsetOf before factorize (zeroed by clear);
  /// factorize overwrites them with the factors.
  double* values() { return values_.data(); }
  void clear();
  /// Factorizes in place. Throws SingularMatrixError("block pivot", unknown) when a pivot
  /// of some D_k is at most `relativeTiny` times the largest entry of its row in A (each
  /// row measured in its own units: a multiplier's pivot −c²/k is small against k).
  void factorize(double relativeTiny);
  /// Solves A x = b in place (b overwritten by x); after factorize. Precondition: no level
  /// wider than kMaxLevelSize (PreconditionError otherwise).
  void solve(double* b) const;
  /// Sign of det A = Π det D_k, after factorize.
  int determinantSign() const { return sign_; }
  /// Multiply-adds of one solve, and the entries the factors hold.
  double solveCost() const { return static_cast<double>(values_.size()); }

 private:
  // Level k holds, row-major and contiguous from base_[k]: A_k,k−1, replaced by F_k when
  // factorized (s × p), the LU of D_k
  // (s × s; its row order in perm_ and 1/U_rr in invDiag_ from start_[k]) and G_k (s × n),
  // with s, p, n the sizes of levels k, k − 1, k + 1.
  int size(int k) const { return k >= 0 && k < levels() ? sizes_[k] : 0; }
  /// solve()'s forward pass over levels k0 … k1 − 1 and its backward pass over levels
  /// k0, k0 − 1, … k1 + 1, all of S unknowns and each neighbour of S.
  template <int S>
  void forwardRun(int k0, int k1, double* b) const;
  template <int S>
  void backwardRun(int k0, int k1, double* b) const;
  std::vector<int> sizes_, start_, levelOf_, base_;
  std::vector<double> values_;
  std::vector<double> work_;  // a column of G_k while factorizing
  std::vector<int> perm_;
  std::vector<double> invDiag_;
  std::vector<double> rowTiny_;  // the pivot threshold of each row of the level
  int maxSize_ = 0, sign_ = 1;
};

}  // namespace slidebeam
