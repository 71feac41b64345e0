// KLU (SuiteSparse) through its C interface: BTF + AMD ordering once, then klu_refactor
// with the kept pivot order, falling back to a pivoting klu_factor when the reused
// pivots become poor (reciprocal pivot growth estimate too small).
#include <klu.h>
#include <umfpack.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/errors.h"
#include "solvers/bordered_band_solver.h"
#include "solvers/linear_solver.h"

namespace slidebeam {
namespace {

// Sign of a permutation vector (by its cycles: a cycle of length L has sign (−1)^(L−1)).
int permutationSign(const int* p, int n) {
  std::vector<char> seen(n, 0);
  int sign = 1;
  for (int i = 0; i < n; ++i) {
    if (seen[i]) continue;
    int len = 0;
    for (int j = i; !seen[j]; j = p[j]) {
      seen[j] = 1;
      ++len;
    }
    if (len % 2 == 0) sign = -sign;
  }
  return sign;
}

class KluSolver final : public LinearSolver {
 public:
  // Defaults: AMD ordering and row scaling by the maximum; COLAMD fills 10x more here,
  // and without scaling the pivots chosen make the solve 5x slower (measured).
  KluSolver() { klu_defaults(&common_); }
  ~KluSolver() override { release(); }

  void analyze(const CscMatrix& A) override {
    release();
    n_ = A.n;
    sym_ = klu_analyze(A.n, const_cast<int*>(A.colPtr.data()), const_cast<int*>(A.rowIdx.data()), &common_);
    if (!sym_)
      throw SingularMatrixError("KLU symbolic analysis failed (status " + std::to_string(common_.status) + ")", -1);
  }

  void factorize(const CscMatrix& A) override {
    require(sym_ != nullptr, "KluSolver::factorize before analyze");
    int* Ap = const_cast<int*>(A.colPtr.data());
    int* Ai = const_cast<int*>(A.rowIdx.data());
    double* Ax = const_cast<double*>(A.values.data());
    ++count_;
    if (num_) {
      const int ok = klu_refactor(Ap, Ai, Ax, sym_, num_, &common_);
      if (ok && common_.status == KLU_OK) {
        klu_rcond(sym_, num_, &common_);
        if (common_.rcond > 1e-12) return;
      }
      klu_free_numeric(&num_, &common_);
    }
    num_ = klu_factor(Ap, Ai, Ax, sym_, &common_);
    if (!num_ || common_.status != KLU_OK) {
      const int col = common_.singular_col >= 0 && common_.singular_col < n_ ? common_.singular_col : -1;
      if (num_) klu_free_numeric(&num_, &common_);
      throw SingularMatrixError("the iteration matrix is singular", col);
    }
  }

  FactorSize factorSize() const override {
    if (!num_) return {};
    return {static_cast<double>(num_->lnz), static_cast<double>(num_->unz)};
  }

  // KLU factors P R⁻¹ A Q = L U block by block (BTF): det A = sign(P) sign(Q) Π U_ii
  // Π R_i with positive row scales R and unit-diagonal L.
  int determinantSign() const override {
    require(num_ != nullptr, "KluSolver::determinantSign before factorize");
    int sign = permutationSign(num_->Pnum, n_) * permutationSign(sym_->Q, n_);
    const double* u = static_cast<const double*>(num_->Udiag);
    for (int i = 0; i < n_; ++i)
      if (u[i] < 0) sign = -sign;
    return sign;
  }

  void solve(double* b) override {
    require(num_ != nullptr, "KluSolver::solve before factorize");
    klu_solve(sym_, num_, n_, 1, b, &common_);
  }

 private:
  void release() {
    if (num_) klu_free_numeric(&num_, &common_);
    if (sym_) klu_free_symbolic(&sym_, &common_);
  }
  klu_common common_;
  klu_symbolic* sym_ = nullptr;
  klu_numeric* num_ = nullptr;
  int n_ = 0;
};

class UmfpackSolver final : public LinearSolver {
 public:
  UmfpackSolver() { umfpack_di_defaults(control_); }
  ~UmfpackSolver() override { release(); }

  void analyze(const CscMatrix& A) override {
    release();
    const int st =
        umfpack_di_symbolic(A.n, A.n, A.colPtr.data(), A.rowIdx.data(), A.values.data(), &sym_, control_, info_);
    if (st != UMFPACK_OK)
      throw SingularMatrixError("UMFPACK symbolic analysis failed (status " + std::to_string(st) + ")", -1);
  }

  void factorize(const CscMatrix& A) override {
    require(sym_ != nullptr, "UmfpackSolver::factorize before analyze");
    A_ = A;  // kept: the solve's iterative refinement needs the factorized matrix
    if (num_) umfpack_di_free_numeric(&num_);
    ++count_;
    const int st = umfpack_di_numeric(A.colPtr.data(), A.rowIdx.data(), A.values.data(), sym_, &num_, control_, info_);
    if (st != UMFPACK_OK)
      throw SingularMatrixError("the iteration matrix is singular (UMFPACK status " + std::to_string(st) + ")", -1);
  }

  FactorSize factorSize() const override {
    if (!num_) return {};
    int lnz, unz, nr, nc, nzud;
    umfpack_di_get_lunz(&lnz, &unz, &nr, &nc, &nzud, num_);
    return {static_cast<double>(lnz), static_cast<double>(unz)};
  }

  int determinantSign() const override {
    require(num_ != nullptr, "UmfpackSolver::determinantSign before factorize");
    double mx = 0, ex = 0, info[UMFPACK_INFO];
    umfpack_di_get_determinant(&mx, &ex, num_, info);
    return mx < 0 ? -1 : 1;
  }

  void solve(double* b) override {
    require(num_ != nullptr, "UmfpackSolver::solve before factorize");
    x_.assign(b, b + A_.n);
    umfpack_di_solve(UMFPACK_A, A_.colPtr.data(), A_.rowIdx.data(), A_.values.data(), b, x_.data(), num_, control_,
                     info_);
  }

 private:
  void release() {
    if (num_) umfpack_di_free_numeric(&num_);
    if (sym_) umfpack_di_free_symbolic(&sym_);
  }
  double control_[UMFPACK_CONTROL], info_[UMFPACK_INFO];
  void *sym_ = nullptr, *num_ = nullptr;
  CscMatrix A_;
  std::vector<double> x_;
};

}  // namespace

std::unique_ptr<LinearSolver> makeLinearSolver(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::Umfpack: return std::make_unique<UmfpackSolver>();
    case LinearSolverKind::Banded: return std::make_unique<BorderedBandSolver>();
    case LinearSolverKind::Auto: return makeAutoLinearSolver();
    case LinearSolverKind::Klu: break;
  }
  return std::make_unique<KluSolver>();
}

LinearSolverKind parseLinearSolverKind(const std::string& name) {
  if (name == "klu") return LinearSolverKind::Klu;
  if (name == "umfpack") return LinearSolverKind::Umfpack;
  if (name == "banded") return LinearSolverKind::Banded;
  if (name == "auto") return LinearSolverKind::Auto;
  throw InputError("unknown linear solver '" + name + "' (use auto, klu, umfpack or banded)");
}

}  // namespace slidebeam
