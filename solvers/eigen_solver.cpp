#include "solvers/eigen_solver.h"

#include <Spectra/GenEigsSolver.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "core/errors.h"

namespace slidebeam {
namespace {

using Complex = std::complex<double>;

// y += A x over the columns j < ncol of a compressed-column matrix.
void multiplyAdd(const CscMatrix& A, const double* x, int ncol, double* y) {
  for (int j = 0; j < ncol; ++j) {
    const double xj = x[j];
    if (xj == 0) continue;
    for (int p = A.colPtr[j]; p < A.colPtr[j + 1]; ++p) y[A.rowIdx[p]] += A.values[p] * xj;
  }
}

// The complex product A x (all columns).
Eigen::VectorXcd multiply(const CscMatrix& A, const Eigen::VectorXcd& x) {
  Eigen::VectorXcd y = Eigen::VectorXcd::Zero(A.n);
  for (int j = 0; j < A.n; ++j)
    for (int p = A.colPtr[j]; p < A.colPtr[j + 1]; ++p) y[A.rowIdx[p]] += A.values[p] * x[j];
  return y;
}

// Factorization of the shifted matrix P with the project's solver; a singular P means an
// eigenvalue sits on the shift (theory §T-12.3). `auto` means KLU here: a shift near an
// eigenvalue makes P nearly singular on purpose, where pivoting over the whole matrix
// keeps digits that pivoting inside the bordered solver's blocks loses (measured on the
// travelling string at EA/EI = 1e14: 7.6e-5 against KLU's 4.1e-5 relative error of the
// first frequency at v/c = 0.9, n = 256), and a few factorizations cost little here.
class ShiftedFactor {
 public:
  ShiftedFactor(const Linearization& lin, double a, double b, LinearSolverKind kind, const std::string& what)
      : solver_(makeLinearSolver(kind == LinearSolverKind::Auto ? LinearSolverKind::Klu : kind)) {
    const auto t0 = std::chrono::steady_clock::now();
    combine(lin, a, b, P_);
    try {
      solver_->analyze(P_);
      solver_->factorize(P_);
    } catch (const SingularMatrixError&) {
      throw NumericalError("eigen: the linearized matrix is singular at the " + what +
                           " (an eigenvalue sits on it: a rigid-body mode or an unconstrained coordinate); "
                           "move the shift, for example shift=\"-0.1\"");
    }
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  void solve(double* b) { solver_->solve(b); }
  double seconds() const { return seconds_; }

 private:
  CscMatrix P_;
  std::unique_ptr<LinearSolver> solver_;
  double seconds_ = 0;
};

// θ-operator of the first-order form A y = λ B y, y = [x (unknowns); v (free rates)],
// A = [0 I; −K −D], B = [E 0; 0 M] (theory (T-47)): y ↦ (A − σB)⁻¹ B y, reduced to one
// solve with P(σ) = K + σD + σ²M (T-48).
class QuadraticOperator {
 public:
  using Scalar = double;
  QuadraticOperator(const Linearization& lin, double sigma, LinearSolverKind kind)
      : lin_(lin),
        sigma_(sigma),
        P_(lin, sigma, sigma * sigma, kind, "shift σ = " + std::to_string(sigma)),
        rhs_(lin.size()) {}
  Eigen::Index rows() const { return lin_.size() + lin_.nFree; }
  double factorSeconds() const { return P_.seconds(); }
  Eigen::Index cols() const { return rows(); }
  void perform_op(const double* in, double* out) const {
    const int n = lin_.size(), nf = lin_.nFree;
    const double* b1 = in;     // E x
    const double* v = in + n;  // rates
    rhs_.setZero();
    multiplyAdd(lin_.M, v, nf, rhs_.data());         // b2 = M v
    multiplyAdd(lin_.D, b1, nf, rhs_.data());        // + D b1
    Eigen::VectorXd mb1 = Eigen::VectorXd::Zero(n);  // + σ M b1
    multiplyAdd(lin_.M, b1, nf, mb1.data());
    rhs_ = -(rhs_ + sigma_ * mb1);
    P_.solve(rhs_.data());
    for (int i = 0; i < n; ++i) out[i] = rhs_[i];
    for (int i = 0; i < nf; ++i) out[n + i] = b1[i] + sigma_ * rhs_[i];
  }

 private:
  const Linearization& lin_;
  double sigma_;
  mutable ShiftedFactor P_;
  mutable Eigen::VectorXd rhs_;
};

// θ-operator of the undamped problem K x = ν M x, ν = −λ² (T-46): x ↦ (K − sM)⁻¹ M x.
class UndampedOperator {
 public:
  using Scalar = double;
  UndampedOperator(const Linearization& lin, double s, LinearSolverKind kind)
      : lin_(lin), P_(lin, 0.0, -s, kind, "shift ν = " + std::to_string(s)) {}
  Eigen::Index rows() const { return lin_.size(); }
  double factorSeconds() const { return P_.seconds(); }
  Eigen::Index cols() const { return rows(); }
  void perform_op(const double* in, double* out) const {
    std::fill(out, out + lin_.size(), 0.0);
    multiplyAdd(lin_.M, in, lin_.nFree, out);
    P_.solve(out);
  }

 private:
  const Linearization& lin_;
  mutable ShiftedFactor P_;
};

struct Candidate {
  Complex lambda;
  Eigen::VectorXcd x;  // unknowns (free coordinates and multipliers)
};

template <class Op>
void arnoldi(Op& op, int nev, const EigenOptions& o, EigenResult& res, Eigen::VectorXcd& theta,
             Eigen::MatrixXcd& vectors) {
  const int n = static_cast<int>(op.rows());
  const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  res.factorSeconds = op.factorSeconds();
  Spectra::GenEigsSolver<Op> eigs(op, nev, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, o.maxRestarts, o.tol, Spectra::SortRule::LargestMagn);
  res.restarts = static_cast<int>(eigs.num_iterations());
  res.operations = static_cast<int>(eigs.num_operations());
  if (eigs.info() != Spectra::CompInfo::Successful) {
    std::ostringstream os;
    os << "eigen: the Krylov iteration did not converge for " << nev << " eigenvalues after " << res.restarts
       << " restarts (maxRestarts = " << o.maxRestarts << ")";
    throw NumericalError(os.str());
  }
  theta = eigs.eigenvalues();
  const auto t0 = std::chrono::steady_clock::now();
  vectors = eigs.eigenvectors();
  res.vectorSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Eigen::MatrixXd toDense(const CscMatrix& A) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(A.n, A.n);
  for (int j = 0; j < A.n; ++j)
    for (int p = A.colPtr[j]; p < A.colPtr[j + 1]; ++p) D(A.rowIdx[p], j) = A.values[p];
  return D;
}

// The dense check path (theory §T-12.3): the constraints eliminated instead of kept,
// q = N y with N an orthonormal basis of the null space of C_Q, and the standard
// eigenproblem of the reduced pencil inverted about the shift, λ = σ + 1/μ (T-49), by
// dense balanced QR. Multipliers of each mode follow from the coordinate rows by least
// squares.
std::vector<Candidate> denseModes(const Linearization& lin, double sigma) {
  const int n = lin.size(), nf = lin.nFree, nm = lin.nMult;
  if (nf > 2000)
    throw InputError("eigen: method=\"dense\" is for models of at most 2000 free coordinates (this one has " +
                     std::to_string(nf) + ")");
  const Eigen::MatrixXd K = toDense(lin.K), D = toDense(lin.D), M = toDense(lin.M);
  const Eigen::MatrixXd C = K.block(nf, 0, nm, nf);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(nf, nf);
  if (nm > 0) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(C.transpose());
    const Eigen::MatrixXd Q = qr.householderQ();
    N = Q.rightCols(nf - qr.rank());
  }
  const int r = static_cast<int>(N.cols());
  const Eigen::MatrixXd Mr = N.transpose() * M.topLeftCorner(nf, nf) * N;
  const Eigen::MatrixXd Kr = N.transpose() * K.topLeftCorner(nf, nf) * N;
  const Eigen::MatrixXd Dr = N.transpose() * D.topLeftCorner(nf, nf) * N;
  Eigen::FullPivLU<Eigen::MatrixXd> P(Kr + sigma * Dr + sigma * sigma * Mr);
  if (!P.isInvertible())
    throw NumericalError("eigen: the reduced matrix is singular at the shift σ = " + std::to_string(sigma) +
                         " (an eigenvalue sits on it); move the shift");
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * r, 2 * r);
  A.topRightCorner(r, r).setIdentity();
  A.bottomLeftCorner(r, r) = -P.solve(Mr);
  A.bottomRightCorner(r, r) = -P.solve(Dr + 2 * sigma * Mr);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success) throw NumericalError("eigen: the dense QR iteration failed");
  std::vector<Candidate> c;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> ct;
  if (nm > 0) ct.compute(C.transpose());
  for (int k = 0; k < 2 * r; ++k) {
    if (std::abs(es.eigenvalues()[k]) == 0) continue;  // μ = 0: no mass in that direction
    const Complex lam = sigma + 1.0 / es.eigenvalues()[k];
    Eigen::VectorXcd x = Eigen::VectorXcd::Zero(n);
    x.head(nf) = N * es.eigenvectors().col(k).head(r);
    if (nm > 0) {
      const Eigen::VectorXcd f =
          (lam * lam * M.topLeftCorner(nf, nf) + lam * D.topLeftCorner(nf, nf) + K.topLeftCorner(nf, nf)) * x.head(nf);
      x.tail(nm) = -(ct.solve(f.real()) + Complex(0, 1) * ct.solve(f.imag()));
    }
    c.push_back({lam, x});
  }
  return c;
}

double frobenius(const CscMatrix& A) {
  double s = 0;
  for (double v : A.values) s += v * v;
  return std::sqrt(s);
}

// The backward error of an eigenpair of the quadratic problem (Tisseur 2000):
// ‖(λ²M + λD + K) x‖ / ((|λ|²‖M‖ + |λ|‖D‖ + ‖K‖) ‖x‖), Frobenius norms.
double relativeResidual(const Linearization& lin, Complex lam, const Eigen::VectorXcd& x) {
  const Eigen::VectorXcd r = lam * lam * multiply(lin.M, x) + lam * multiply(lin.D, x) + multiply(lin.K, x);
  const double den =
      (std::norm(lam) * frobenius(lin.M) + std::abs(lam) * frobenius(lin.D) + frobenius(lin.K)) * x.norm();
  return den > 0 ? r.norm() / den : 0.0;
}

}  // namespace

double dampingRatio(Complex lambda) {
  const double a = std::abs(lambda);
  return a > 0 ? -lambda.real() / a : 0.0;
}

bool isStable(Complex lambda, double scale, double tol) { return lambda.real() <= tol * scale; }

EigenResult solveModes(const Linearization& lin, const EigenOptions& o) {
  require(o.modes >= 1, "solveModes: modes must be >= 1");
  const auto t0 = std::chrono::steady_clock::now();
  EigenResult res;
  res.symmetric = lin.symmetric();
  const bool undamped = lin.undamped();
  const int n = lin.size();
  if (o.frequency >= 0 && !undamped && o.method != EigenOptions::Method::Dense)
    throw InputError(
        "eigen: attribute 'frequency' needs an undamped, non-gyroscopic problem (this one has damping or "
        "gyroscopic terms, whose modes would need a complex shift); use 'shift'");
  // Eigenvalues below 1e-7 of the mesh's highest frequency sqrt(‖K‖/‖M‖) are zero to
  // working precision (ν = ω² carries a round-off of eps‖K‖/‖M‖, so ω one of
  // 1.5e-8 sqrt(‖K‖/‖M‖)): rigid-body modes, reported as λ = 0, one row per vector.
  const double zero = 1e-7 * std::sqrt(frobenius(lin.K) / std::max(frobenius(lin.M), 1e-300));
  std::vector<Candidate> cand;
  const bool small = n + lin.nFree < 2 * o.modes + 8;  // too small for a Krylov space
  if (o.method == EigenOptions::Method::Dense || small) {
    res.method = "dense";
    cand = denseModes(lin, o.shift);
  } else if (undamped && o.method == EigenOptions::Method::Auto) {
    res.method = "undamped";
    const double s = o.frequency >= 0 ? std::pow(2 * M_PI * o.frequency, 2) : -o.shift * o.shift;
    UndampedOperator op(lin, s, o.linear);
    Eigen::VectorXcd theta;
    Eigen::MatrixXcd V;
    arnoldi(op, std::min(o.modes + 2, n - 2), o, res, theta, V);
    for (int k = 0; k < theta.size(); ++k) {
      const Complex nu = s + 1.0 / theta[k];
      if (std::sqrt(std::abs(nu)) <= zero) {  // a rigid-body mode: λ = 0, one row
        cand.push_back({0.0, V.col(k)});
        continue;
      }
      const Complex w = std::sqrt(-nu);  // λ = ±w
      cand.push_back({w, V.col(k)});
      cand.push_back({-w, V.col(k)});
    }
  } else {
    res.method = "quadratic";
    QuadraticOperator op(lin, o.shift, o.linear);
    Eigen::VectorXcd theta;
    Eigen::MatrixXcd V;
    arnoldi(op, std::min(2 * o.modes + 2, n + lin.nFree - 2), o, res, theta, V);
    for (int k = 0; k < theta.size(); ++k) cand.push_back({o.shift + 1.0 / theta[k], V.col(k).head(n)});
  }
  // One row per mode: of a complex pair the member with Im λ > 0; real eigenvalues (a
  // divergence pair ±s included) are all kept.
  double scale = 0;
  for (const auto& c : cand) scale = std::max(scale, std::abs(c.lambda));
  const double tiny = 1e-9 * std::max(scale, 1e-300);
  auto parallel = [](const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
    return std::abs(a.dot(b)) >= (1 - 1e-6) * a.norm() * b.norm();
  };
  std::vector<Candidate> kept;
  for (auto& c : cand) {
    if (std::abs(c.lambda) <= zero) c.lambda = 0.0;
    if (std::abs(c.lambda.imag()) <= tiny)
      c.lambda = c.lambda.real();
    else if (c.lambda.imag() < 0)
      continue;
    bool dup = false;
    for (const auto& k : kept) dup = dup || (std::abs(k.lambda - c.lambda) <= tiny && parallel(k.x, c.x));
    if (!dup) kept.push_back(std::move(c));
  }
  // The modes nearest the target, then in increasing |λ|.
  auto distance = [&](const Candidate& c) {
    return o.frequency >= 0 ? std::abs(std::abs(c.lambda) - 2 * M_PI * o.frequency) : std::abs(c.lambda - o.shift);
  };
  std::sort(kept.begin(), kept.end(),
            [&](const Candidate& a, const Candidate& b) { return distance(a) < distance(b); });
  if (static_cast<int>(kept.size()) > o.modes) kept.resize(o.modes);
  std::stable_sort(kept.begin(), kept.end(),
                   [](const Candidate& a, const Candidate& b) { return std::abs(a.lambda) < std::abs(b.lambda); });
  for (auto& c : kept) {
    EigenMode m;
    m.lambda = c.lambda;
    if (lin.nFree > 0) {
      Eigen::Index imax = 0;
      c.x.head(lin.nFree).cwiseAbs().maxCoeff(&imax);
      const Complex pivot = c.x[imax];
      if (std::abs(pivot) > 0) c.x /= pivot;
    }
    m.residual = relativeResidual(lin, m.lambda, c.x);
    m.shape = c.x.head(lin.nFree);
    res.modes.push_back(std::move(m));
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace slidebeam
