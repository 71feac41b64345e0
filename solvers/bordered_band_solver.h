// A direct solver shaped like a beam chain (docs/theory.md §T-7.3): the iteration matrix
// of beams, bodies and their joints couples each node to its neighbours only, except for
// a few dense rows and columns (the free domain boundaries X_k, which couple to every
// node of their domains). With those as a border B and the rest I,
//
//   ⎡A_II A_IB⎤ ⎡x_I⎤   ⎡b_I⎤      A_II block tridiagonal over the levels of a breadth-
//   ⎣A_BI A_BB⎦ ⎣x_B⎦ = ⎣b_B⎦,     first search (solvers/block_tridiagonal_lu.h),
//                                  S = A_BB − A_BI A_II⁻¹ A_IB (dense, |B| × |B|),
//
// solved as y = A_II⁻¹ b_I, x_B = S⁻¹(b_B − A_BI y), x_I = y − (A_II⁻¹ A_IB) x_B. An
// unknown without a diagonal entry (a multiplier) joins the level of a coordinate it
// constrains, so that each diagonal block is a small saddle point that pivoting inside
// the block can factor. When a pivot is too small (A_II singular although A is not, or
// unstable without pivoting across levels), the factorization falls back to KLU.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <vector>

#include "solvers/block_tridiagonal_lu.h"
#include "solvers/linear_solver.h"

namespace slidebeam {

class BorderedBandSolver final : public LinearSolver {
 public:
  BorderedBandSolver();
  ~BorderedBandSolver() override;

  /// The structure a pattern gets: border size, the levels of A_II and the largest.
  struct Structure {
    int n = 0, border = 0, levels = 0, maxLevel = 0;
    double interiorCost = 0;  // multiply-adds of one solve with A_II
    /// Multiply-adds of one solve (blocks, border products), to compare with a sparse LU.
    double solveCost() const;
  };
  /// Ordering and border of the pattern of A (with its values: a zero diagonal marks a
  /// multiplier), without factorizing.
  static Structure structureOf(const CscMatrix& A);
  /// Whether the bordered blocks pay against KLU for this pattern: levels of at most 24
  /// unknowns, a border of at most 24, at least 64 unknowns.
  static bool pays(const Structure& s);

  /// An analyzed solver for the pattern of A if `accept` takes the structure of its
  /// ordering, else null: one breadth-first search serves the decision and the analysis.
  static std::unique_ptr<BorderedBandSolver> analyzedIf(const CscMatrix& A,
                                                        const std::function<bool(const Structure&)>& accept);
  void analyze(const CscMatrix& A) override;
  void factorize(const CscMatrix& A) override;
  void solve(double* b) override;
  FactorSize factorSize() const override;
  int determinantSign() const override;
  const std::vector<int>& borderUnknowns() const override;
  bool replaceBorder(const double* columns, int nq) override;
  const Structure& structure() const { return st_; }
  /// Whether the last factorization fell back to KLU.
  bool fellBack() const { return fallbackActive_; }

 private:
  struct Ordering;
  void analyze(const CscMatrix& A, Ordering&& o);
  /// Y = A_II⁻¹ A_IB and the LU of the Schur complement S = A_BB − A_BI Y; throws
  /// SingularMatrixError on a vanishing pivot of S.
  void formSchur();
  Structure st_;
  std::vector<int> interior_, border_;  // old indices, in the new order
  std::vector<int> posOf_;              // old index → position in I (≥ 0) or −1 − position in B
  // Destination of every CSC entry: 0 A_II, 1 A_IB, 2 A_BI, 3 A_BB, with its offset.
  std::vector<unsigned char> kind_;
  std::vector<int> offset_;
  BlockTridiagonalLU blocks_;
  Eigen::MatrixXd AIB_, ABI_, ABB_, Y_;  // Y = A_II⁻¹ A_IB
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;
  std::vector<double> y_;
  Eigen::VectorXd xb_;
  std::unique_ptr<LinearSolver> fallback_;
  bool fallbackAnalyzed_ = false, fallbackActive_ = false;
  bool factored_ = false;  // a factorization (with its border) is ready to solve with
};

/// LinearSolverKind::Auto: KLU, replaced by a BorderedBandSolver after the first
/// factorization where the blocks' solve costs at most 1.5 times KLU's factor entries.
std::unique_ptr<LinearSolver> makeAutoLinearSolver();

}  // namespace slidebeam
