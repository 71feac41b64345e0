#include "solvers/bordered_band_solver.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace slidebeam {

// The ordering of a pattern: border B (dense rows/columns), interior I in reverse
// Cuthill–McKee order, and the band widths of A_II in that order.
struct BorderedBandSolver::Ordering {
  std::vector<int> interior, border, posOf;
  Structure st;

  explicit Ordering(const CscMatrix& A) {
    const int n = A.n;
    st.n = n;
    // Symmetrized adjacency without the diagonal.
    std::vector<std::vector<int>> adj(n);
    for (int j = 0; j < n; ++j)
      for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) {
        const int i = A.rowIdx[k];
        if (i == j) continue;
        adj[i].push_back(j);
        adj[j].push_back(i);
      }
    std::vector<int> degree(n);
    for (int i = 0; i < n; ++i) {
      std::sort(adj[i].begin(), adj[i].end());
      adj[i].erase(std::unique(adj[i].begin(), adj[i].end()), adj[i].end());
      degree[i] = static_cast<int>(adj[i].size());
    }
    // Border: rows/columns coupled to far more unknowns than a node of a beam is (a free
    // boundary couples to every node of its domains).
    std::vector<int> sorted = degree;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const int median = n ? sorted[n / 2] : 0;
    const int dense = std::max(32, 8 * median);
    posOf.assign(n, 0);
    std::vector<char> isBorder(n, 0);
    for (int i = 0; i < n; ++i)
      if (degree[i] > dense) {
        isBorder[i] = 1;
        posOf[i] = -1 - static_cast<int>(border.size());
        border.push_back(i);
      }
    std::vector<int> inner(n, 0);  // degree within the interior
    for (int i = 0; i < n; ++i)
      if (!isBorder[i])
        for (int j : adj[i]) inner[i] += !isBorder[j];
    // Reverse Cuthill–McKee per connected component, from a pseudo-peripheral start.
    std::vector<char> seen(n, 0);
    std::vector<int> order, level;
    order.reserve(n);
    auto bfs = [&](int start, std::vector<int>& out) {
      out.clear();
      out.push_back(start);
      seen[start] = 1;
      std::vector<int> next;
      for (std::size_t h = 0; h < out.size(); ++h) {
        next.clear();
        for (int j : adj[out[h]])
          if (!isBorder[j] && !seen[j]) {
            seen[j] = 1;
            next.push_back(j);
          }
        std::sort(next.begin(), next.end(), [&](int a, int b) { return inner[a] < inner[b]; });
        out.insert(out.end(), next.begin(), next.end());
      }
    };
    for (int s = 0; s < n; ++s) {
      if (isBorder[s] || seen[s]) continue;
      int start = s;
      for (int i = s; i < n; ++i)  // lowest interior degree among the unseen
        if (!isBorder[i] && !seen[i] && inner[i] < inner[start]) start = i;
      bfs(start, level);  // the last node reached is far from the start: begin there
      for (int v : level) seen[v] = 0;
      bfs(level.back(), level);
      order.insert(order.end(), level.begin(), level.end());
    }
    std::reverse(order.begin(), order.end());
    interior = std::move(order);
    for (int p = 0; p < static_cast<int>(interior.size()); ++p) posOf[interior[p]] = p;
    for (int j = 0; j < n; ++j)  // band widths of A_II in that order (border entries are < 0)
      for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) {
        const int pi = posOf[A.rowIdx[k]], pj = posOf[j];
        if (pi < 0 || pj < 0) continue;
        st.lower = std::max(st.lower, pi - pj);
        st.upper = std::max(st.upper, pj - pi);
      }
    st.border = static_cast<int>(border.size());
  }
};

double BorderedBandSolver::Structure::solveCost() const {
  const double ni = n - border;
  return ni * (2.0 * lower + upper + 1) + 2.0 * ni * border + double(border) * border;
}

BorderedBandSolver::BorderedBandSolver() = default;
BorderedBandSolver::~BorderedBandSolver() = default;

BorderedBandSolver::Structure BorderedBandSolver::structureOf(const CscMatrix& A) { return Ordering(A).st; }

bool BorderedBandSolver::pays(const Structure& s) {
  return s.n >= 64 && s.border <= 24 && s.lower + s.upper <= 48 && s.n - s.border > 0;
}

void BorderedBandSolver::analyze(const CscMatrix& A) {
  Ordering o(A);
  st_ = o.st;
  interior_ = std::move(o.interior);
  border_ = std::move(o.border);
  posOf_ = std::move(o.posOf);
  const int ni = static_cast<int>(interior_.size()), m = st_.border;
  width_ = 2 * st_.lower + st_.upper + 1;
  band_.assign(static_cast<std::size_t>(ni) * width_, 0.0);
  lower_.assign(static_cast<std::size_t>(ni) * st_.lower, 0.0);
  invDiag_.assign(ni, 0.0);
  pivot_.assign(ni, 0);
  AIB_.setZero(ni, m);
  ABI_.setZero(m, ni);
  ABB_.setZero(m, m);
  y_.assign(ni, 0.0);
  kind_.assign(A.rowIdx.size(), 0);
  offset_.assign(A.rowIdx.size(), 0);
  for (int j = 0; j < A.n; ++j)
    for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) {
      const int pi = posOf_[A.rowIdx[k]], pj = posOf_[j];
      if (pi >= 0 && pj >= 0) {
        kind_[k] = 0;
        offset_[k] = pi * width_ + (pj - pi + st_.lower);
      } else if (pi >= 0) {
        kind_[k] = 1;
        offset_[k] = (-1 - pj) * ni + pi;
      } else if (pj >= 0) {
        kind_[k] = 2;
        offset_[k] = pj * m + (-1 - pi);
      } else {
        kind_[k] = 3;
        offset_[k] = (-1 - pj) * m + (-1 - pi);
      }
    }
  fallbackAnalyzed_ = fallbackActive_ = false;
}

// Gaussian elimination with partial pivoting inside the band (LAPACK's dgbtf2 layout,
// row-wise): the interchanges are applied to the columns from k on only, so the
// multipliers of column k stay where step k left them and the forward solve applies
// "swap, then eliminate" step by step.
void BorderedBandSolver::factorBand() {
  const int n = static_cast<int>(interior_.size()), kl = st_.lower, w = width_;
  const int reach = st_.lower + st_.upper;
  double scale = 0;
  for (double v : band_) scale = std::max(scale, std::abs(v));
  const double tiny = 1e-14 * scale;
  swaps_ = 0;
  for (int k = 0; k < n; ++k) {
    const int last = std::min(n - 1, k + kl), right = std::min(n - 1, k + reach);
    int p = k;
    double best = std::abs(band_[k * w + kl]);
    for (int r = k + 1; r <= last; ++r) {
      const double v = std::abs(band_[r * w + (k - r + kl)]);
      if (v > best) {
        best = v;
        p = r;
      }
    }
    if (!(best > tiny)) throw SingularMatrixError("band pivot", interior_[k]);
    pivot_[k] = p;
    if (p != k) {
      ++swaps_;
      for (int c = k; c <= right; ++c) std::swap(band_[k * w + (c - k + kl)], band_[p * w + (c - p + kl)]);
    }
    const double* rowK = &band_[k * w + kl - k];  // rowK[c] = U(k, c)
    const double inv = 1.0 / rowK[k];
    invDiag_[k] = inv;
    double* lk = &lower_[static_cast<std::size_t>(k) * kl];
    for (int r = k + 1; r <= last; ++r) {
      double* rowR = &band_[r * w + kl - r];
      const double l = rowR[k] * inv;
      rowR[k] = 0.0;
      lk[r - k - 1] = l;
      if (l != 0.0)
        for (int c = k + 1; c <= right; ++c) rowR[c] -= l * rowK[c];
    }
  }
}

void BorderedBandSolver::solveBand(double* y) const {
  const int n = static_cast<int>(interior_.size()), kl = st_.lower, w = width_;
  const int reach = st_.lower + st_.upper;
  for (int k = 0; k < n; ++k) {  // L of column k is contiguous in lower_
    if (pivot_[k] != k) std::swap(y[k], y[pivot_[k]]);
    const double yk = y[k];
    if (yk == 0.0) continue;
    const int count = std::min(n - 1, k + kl) - k;
    const double* lk = &lower_[static_cast<std::size_t>(k) * kl];
    double* yr = y + k + 1;
    for (int r = 0; r < count; ++r) yr[r] -= lk[r] * yk;
  }
  for (int i = n - 1; i >= 0; --i) {
    const double* row = &band_[i * w + kl - i];
    const int right = std::min(n - 1, i + reach);
    // Four partial sums: one chain of dependent additions would bind the loop to the
    // adder's latency (measured 2× slower at reach 18).
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int c = i + 1;
    for (; c + 3 <= right; c += 4) {
      s0 += row[c] * y[c];
      s1 += row[c + 1] * y[c + 1];
      s2 += row[c + 2] * y[c + 2];
      s3 += row[c + 3] * y[c + 3];
    }
    for (; c <= right; ++c) s0 += row[c] * y[c];
    y[i] = (y[i] - ((s0 + s1) + (s2 + s3))) * invDiag_[i];
  }
}

void BorderedBandSolver::factorize(const CscMatrix& A) {
  require(A.rowIdx.size() == kind_.size(), "BorderedBandSolver::factorize before analyze (or another pattern)");
  ++count_;
  std::fill(band_.begin(), band_.end(), 0.0);
  AIB_.setZero();
  ABI_.setZero();
  ABB_.setZero();
  double* dest[4] = {band_.data(), AIB_.data(), ABI_.data(), ABB_.data()};
  for (std::size_t k = 0; k < kind_.size(); ++k) dest[kind_[k]][offset_[k]] += A.values[k];
  try {
    factorBand();
    const int m = st_.border;
    if (m > 0) {
      Y_ = AIB_;
      for (int q = 0; q < m; ++q) solveBand(Y_.col(q).data());
      schur_.compute(ABB_ - ABI_ * Y_);
      const Eigen::MatrixXd& lu = schur_.matrixLU();
      const double big = lu.diagonal().cwiseAbs().maxCoeff();
      for (int q = 0; q < m; ++q)
        if (!(std::abs(lu(q, q)) > 1e-13 * big)) throw SingularMatrixError("Schur pivot", border_[q]);
      xb_.resize(m);
    }
    fallbackActive_ = false;
  } catch (const SingularMatrixError&) {
    // A_II or S is singular or unstable in this order: KLU (full pivoting over the whole
    // matrix) decides, and reports a truly singular matrix itself.
    if (!fallback_) fallback_ = makeLinearSolver(LinearSolverKind::Klu);
    if (!fallbackAnalyzed_) {
      fallback_->analyze(A);
      fallbackAnalyzed_ = true;
    }
    fallback_->factorize(A);
    fallbackActive_ = true;
  }
}

void BorderedBandSolver::solve(double* b) {
  if (fallbackActive_) {
    fallback_->solve(b);
    return;
  }
  require(count_ > 0, "BorderedBandSolver::solve before factorize");
  const int ni = static_cast<int>(interior_.size()), m = st_.border;
  for (int p = 0; p < ni; ++p) y_[p] = b[interior_[p]];
  solveBand(y_.data());
  Eigen::Map<Eigen::VectorXd> y(y_.data(), ni);
  if (m > 0) {
    for (int q = 0; q < m; ++q) xb_[q] = b[border_[q]];
    xb_.noalias() -= ABI_ * y;
    xb_ = schur_.solve(xb_);
    y.noalias() -= Y_ * xb_;
    for (int q = 0; q < m; ++q) b[border_[q]] = xb_[q];
  }
  for (int p = 0; p < ni; ++p) b[interior_[p]] = y_[p];
}

LinearSolver::FactorSize BorderedBandSolver::factorSize() const {
  if (fallbackActive_) return fallback_->factorSize();
  const double ni = static_cast<double>(interior_.size()), m = st_.border;
  return {ni * st_.lower + m * m, ni * (st_.lower + st_.upper + 1) + ni * m};
}

int BorderedBandSolver::determinantSign() const {
  if (fallbackActive_) return fallback_->determinantSign();
  require(count_ > 0, "BorderedBandSolver::determinantSign before factorize");
  // A symmetric permutation keeps det A = det A_II · det S; det A_II = (−1)^swaps Π U_kk.
  int sign = swaps_ % 2 ? -1 : 1;
  const int kl = st_.lower;
  for (std::size_t k = 0; k < interior_.size(); ++k)
    if (band_[k * width_ + kl] < 0) sign = -sign;
  if (st_.border > 0 && schur_.determinant() < 0) sign = -sign;
  return sign;
}

namespace {

// LinearSolverKind::Auto: KLU for the first factorization of a pattern; then the
// bordered band if the pattern has that shape (BorderedBandSolver::pays) and one of its
// solves costs at most half the entries of KLU's factors (measured on the spaghetti: a
// band of 9 + 9 needs 51 000 multiply-adds against KLU's 29 000 entries, and runs no
// faster). Deterministic: the choice depends on the pattern and KLU's first factors only.
class AutoLinearSolver final : public LinearSolver {
 public:
  void analyze(const CscMatrix& A) override {
    chosen_ = makeLinearSolver(LinearSolverKind::Klu);
    chosen_->analyze(A);
    decided_ = false;
  }
  void factorize(const CscMatrix& A) override {
    require(chosen_ != nullptr, "AutoLinearSolver::factorize before analyze");
    ++count_;
    chosen_->factorize(A);
    if (decided_) return;
    decided_ = true;
    const BorderedBandSolver::Structure s = BorderedBandSolver::structureOf(A);
    const FactorSize f = chosen_->factorSize();
    if (!BorderedBandSolver::pays(s) || s.solveCost() > 0.5 * (f.nnzL + f.nnzU)) return;
    auto band = std::make_unique<BorderedBandSolver>();
    band->analyze(A);
    band->factorize(A);
    chosen_ = std::move(band);
  }
  void solve(double* b) override { chosen_->solve(b); }
  FactorSize factorSize() const override { return chosen_ ? chosen_->factorSize() : FactorSize{}; }
  int determinantSign() const override { return chosen_->determinantSign(); }

 private:
  std::unique_ptr<LinearSolver> chosen_;
  bool decided_ = false;
};

}  // namespace

std::unique_ptr<LinearSolver> makeAutoLinearSolver() { return std::make_unique<AutoLinearSolver>(); }

}  // namespace slidebeam
