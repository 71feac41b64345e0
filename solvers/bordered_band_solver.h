// A direct solver shaped like a beam chain (docs/theory.md §T-7.3): the iteration matrix
// of beams, bodies and their joints is banded after a reverse Cuthill–McKee ordering,
// except for a few dense rows and columns (the free domain boundaries X_k, which couple
// to every node of their domains). With those as a border B and the rest I,
//
//   ⎡A_II A_IB⎤ ⎡x_I⎤   ⎡b_I⎤      A_II = P L U (banded, partial pivoting within the band),
//   ⎣A_BI A_BB⎦ ⎣x_B⎦ = ⎣b_B⎦,     S = A_BB − A_BI A_II⁻¹ A_IB (dense, |B| × |B|),
//
// solved as y = A_II⁻¹ b_I, x_B = S⁻¹(b_B − A_BI y), x_I = y − (A_II⁻¹ A_IB) x_B. The
// band is stored row by row in contiguous memory, so the triangular solves stream it.
// When a pivot of the band is too small (A_II singular although A is not, or unstable
// without pivoting across the border), the factorization falls back to KLU.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "solvers/linear_solver.h"

namespace slidebeam {

class BorderedBandSolver final : public LinearSolver {
 public:
  BorderedBandSolver();
  ~BorderedBandSolver() override;

  /// The structure a pattern gets: border size and the band's lower/upper widths.
  struct Structure {
    int n = 0, border = 0, lower = 0, upper = 0;
    /// Multiply-adds of one solve (band, border products), to compare with a sparse LU.
    double solveCost() const;
  };
  /// Ordering and border of the pattern of A, without factorizing.
  static Structure structureOf(const CscMatrix& A);
  /// Whether the bordered band pays against KLU for this pattern: a band at most 48 wide,
  /// a border of at most 24, at least 64 unknowns.
  static bool pays(const Structure& s);

  void analyze(const CscMatrix& A) override;
  void factorize(const CscMatrix& A) override;
  void solve(double* b) override;
  FactorSize factorSize() const override;
  int determinantSign() const override;
  const Structure& structure() const { return st_; }
  /// Whether the last factorization fell back to KLU.
  bool fellBack() const { return fallbackActive_; }

 private:
  struct Ordering;
  void factorBand();
  void solveBand(double* y) const;
  Structure st_;
  std::vector<int> interior_, border_;  // old indices, in the new order
  std::vector<int> posOf_;              // old index → position in I (≥ 0) or −1 − position in B
  // Destination of every CSC entry: 0 band, 1 A_IB, 2 A_BI, 3 A_BB, with its offset.
  std::vector<unsigned char> kind_;
  std::vector<int> offset_;
  int width_ = 0;                // stored entries per band row: 2·lower + upper + 1
  std::vector<double> band_;     // row i, column j at i·width_ + (j − i + lower); U after factorizing
  std::vector<double> lower_;    // multipliers of column k at k·lower + (r − k − 1), r > k
  std::vector<double> invDiag_;  // 1/U(k, k)
  std::vector<int> pivot_;
  int swaps_ = 0;
  Eigen::MatrixXd AIB_, ABI_, ABB_, Y_;  // Y = A_II⁻¹ A_IB
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;
  std::vector<double> y_;
  Eigen::VectorXd xb_;
  std::unique_ptr<LinearSolver> fallback_;
  bool fallbackAnalyzed_ = false, fallbackActive_ = false;
};

/// LinearSolverKind::Auto: KLU, replaced by a BorderedBandSolver after the first
/// factorization where the band's solve costs at most half of KLU's factor entries.
std::unique_ptr<LinearSolver> makeAutoLinearSolver();

}  // namespace slidebeam
