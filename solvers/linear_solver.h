// Sparse direct solution of the (unsymmetric, saddle-point) iteration matrix.
// The symbolic analysis (ordering) is done once per pattern; numeric factorizations
// reuse it (docs/theory.md §T-7.2).
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/sparse_assembler.h"

namespace slidebeam {

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Symbolic analysis of the pattern of A; call once per pattern.
  virtual void analyze(const CscMatrix& A) = 0;
  /// Numeric factorization of A (same pattern). Throws SingularMatrixError.
  virtual void factorize(const CscMatrix& A) = 0;
  /// Solves A x = b in place (b overwritten by x).
  virtual void solve(double* b) = 0;
  /// Factorizations done so far.
  int factorizations() const { return count_; }
  /// Entries of the L and U factors of the last factorization (fill-in studies).
  struct FactorSize {
    double nnzL = 0, nnzU = 0;
  };
  virtual FactorSize factorSize() const = 0;
  /// Sign of det(A) of the last factorization (+1 or −1): a change along a static path
  /// marks a limit or bifurcation point (docs/theory.md §T-13.3).
  virtual int determinantSign() const = 0;
  /// Unknowns whose rows and columns replaceBorder can renew without factorizing the
  /// rest again (a bordered solver's dense border); empty for a solver without one.
  virtual const std::vector<int>& borderUnknowns() const { return noBorder(); }
  /// Renews the border of the last factorization (docs/theory.md (T-65)): `columns` holds,
  /// column-major with n rows, the new column of each borderUnknowns() entry; the border
  /// rows take their transposes over the first nq unknowns (the coordinates: exact where
  /// that block is symmetric) and keep their entries in the other columns. The factors
  /// of the rest are kept, so the matrix solved with is an approximation, for modified
  /// Newton. Returns false when the renewed border makes the factorization singular; the
  /// solver must then be factorized again before the next solve.
  virtual bool replaceBorder(const double* columns, int nq) { return false; }

 protected:
  /// The empty border, for solvers without one (or without a factorization of their own).
  static const std::vector<int>& noBorder() {
    static const std::vector<int> none;
    return none;
  }
  int count_ = 0;
};

/// Klu: sparse LU (BTF + AMD), the general path. Umfpack: multifrontal sparse LU.
/// Banded: the bordered band of beam chains (solvers/bordered_band_solver.h), KLU when
/// its band pivots fail. Auto: Banded when the pattern has that shape, else Klu.
enum class LinearSolverKind { Klu, Umfpack, Banded, Auto };
std::unique_ptr<LinearSolver> makeLinearSolver(LinearSolverKind kind);
/// "klu", "umfpack", "banded" or "auto"; InputError otherwise.
LinearSolverKind parseLinearSolverKind(const std::string& name);

}  // namespace slidebeam
