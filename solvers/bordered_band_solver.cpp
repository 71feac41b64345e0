#include "solvers/bordered_band_solver.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace slidebeam {

// The ordering of a pattern: border B (dense rows/columns), and the interior I level by
// level of a breadth-first search from a pseudo-peripheral unknown, per connected
// component. A level of a breadth-first search touches only its two neighbours, so A_II
// is block tridiagonal over the levels.
struct BorderedBandSolver::Ordering {
  std::vector<int> interior, border, posOf, levelSizes;
  Structure st;

  explicit Ordering(const CscMatrix& A) {
    const int n = A.n;
    st.n = n;
    // Symmetrized adjacency without the diagonal; which unknowns have a diagonal entry.
    std::vector<std::vector<int>> adj(n);
    std::vector<char> hasDiagonal(n, 0);
    for (int j = 0; j < n; ++j)
      for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) {
        const int i = A.rowIdx[k];
        if (i == j) {
          hasDiagonal[j] = A.values.empty() || A.values[k] != 0.0;
          continue;
        }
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
    // An interior unknown without a diagonal entry (a multiplier) is carried by the
    // first interior neighbour that has one: the search runs over the carriers, and each
    // multiplier lands in its carrier's level.
    std::vector<int> carrier(n);
    for (int i = 0; i < n; ++i) {
      carrier[i] = i;
      if (isBorder[i] || hasDiagonal[i]) continue;
      for (int j : adj[i])
        if (!isBorder[j] && hasDiagonal[j]) {
          carrier[i] = j;
          break;
        }
    }
    std::vector<std::vector<int>> carried(n), links(n);  // the carriers' graph
    for (int i = 0; i < n; ++i) {
      if (isBorder[i]) continue;
      carried[carrier[i]].push_back(i);
      for (int j : adj[i])
        if (!isBorder[j] && carrier[j] != carrier[i]) links[carrier[i]].push_back(carrier[j]);
    }
    for (auto& l : links) {
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
    }
    std::vector<char> seen(n, 0);
    std::vector<int> level(n, -1), reached, starts;
    // Breadth-first search over the carriers from `start`: visit order and levels.
    auto bfs = [&](int start, int firstLevel) {
      reached.assign(1, start);
      seen[start] = 1;
      level[start] = firstLevel;
      for (std::size_t h = 0; h < reached.size(); ++h)
        for (int j : links[reached[h]])
          if (!seen[j]) {
            seen[j] = 1;
            level[j] = level[reached[h]] + 1;
            reached.push_back(j);
          }
    };
    int levels = 0;
    for (int s = 0; s < n; ++s) {
      if (isBorder[s] || carrier[s] != s || seen[s]) continue;
      bfs(s, 0);  // the last carrier reached is far from s: start again from there
      for (int v : reached) seen[v] = 0;
      bfs(reached.back(), levels);
      const int last = level[reached.back()];
      levelSizes.resize(last + 1, 0);
      std::vector<std::vector<int>> byLevel(last + 1 - levels);
      for (int v : reached)
        byLevel[level[v] - levels].insert(byLevel[level[v] - levels].end(), carried[v].begin(), carried[v].end());
      for (auto& members : byLevel) {
        levelSizes[levels++] = static_cast<int>(members.size());
        interior.insert(interior.end(), members.begin(), members.end());
      }
    }
    for (int p = 0; p < static_cast<int>(interior.size()); ++p) posOf[interior[p]] = p;
    st.border = static_cast<int>(border.size());
    st.levels = levels;
    for (int k = 0; k < levels; ++k) {
      const int s = levelSizes[k], p = k ? levelSizes[k - 1] : 0, q = k + 1 < levels ? levelSizes[k + 1] : 0;
      st.maxLevel = std::max(st.maxLevel, s);
      st.interiorCost += double(s) * (p + s + q);
    }
  }
};

double BorderedBandSolver::Structure::solveCost() const {
  const double ni = n - border;
  return interiorCost + 2.0 * ni * border + double(border) * border;
}

BorderedBandSolver::BorderedBandSolver() = default;
BorderedBandSolver::~BorderedBandSolver() = default;

BorderedBandSolver::Structure BorderedBandSolver::structureOf(const CscMatrix& A) { return Ordering(A).st; }

bool BorderedBandSolver::pays(const Structure& s) {
  return s.n >= 64 && s.border <= 24 && s.maxLevel <= 24 && s.n - s.border > 0;
}

void BorderedBandSolver::analyze(const CscMatrix& A) {
  Ordering o(A);
  st_ = o.st;
  interior_ = std::move(o.interior);
  border_ = std::move(o.border);
  posOf_ = std::move(o.posOf);
  blocks_.setLevels(o.levelSizes);
  const int ni = static_cast<int>(interior_.size()), m = st_.border;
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
        offset_[k] = blocks_.offsetOf(pi, pj);
        require(offset_[k] >= 0, "BorderedBandSolver: an entry outside the block tridiagonal");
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

void BorderedBandSolver::factorize(const CscMatrix& A) {
  require(A.rowIdx.size() == kind_.size(), "BorderedBandSolver::factorize before analyze (or another pattern)");
  ++count_;
  factored_ = false;
  blocks_.clear();
  AIB_.setZero();
  ABI_.setZero();
  ABB_.setZero();
  double* dest[4] = {blocks_.values(), AIB_.data(), ABI_.data(), ABB_.data()};
  for (std::size_t k = 0; k < kind_.size(); ++k) dest[kind_[k]][offset_[k]] += A.values[k];
  try {
    // Levels wider than the block solve supports (a pattern that is no chain, forced to
    // `banded`): KLU, as for a failed pivot.
    if (blocks_.maxLevelSize() > BlockTridiagonalLU::kMaxLevelSize) throw SingularMatrixError("level too wide", -1);
    try {
      blocks_.factorize(1e-14);
    } catch (const SingularMatrixError& e) {
      throw SingularMatrixError(e.what(), interior_[e.column()]);
    }
    formSchur();
    fallbackActive_ = false;
    factored_ = true;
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
    factored_ = true;
  }
}

void BorderedBandSolver::formSchur() {
  const int m = st_.border;
  if (m == 0) return;
  Y_ = AIB_;
  for (int q = 0; q < m; ++q) blocks_.solve(Y_.col(q).data());
  const Eigen::MatrixXd P = ABI_ * Y_;
  schur_.compute(ABB_ - P);
  // A pivot is tested against the terms S = A_BB − A_BI Y cancelled to form it (against
  // the largest pivot alone, a 1×1 complement could never fail).
  const Eigen::MatrixXd& lu = schur_.matrixLU();
  const double big = (ABB_.cwiseAbs() + P.cwiseAbs()).maxCoeff();
  for (int q = 0; q < m; ++q)
    if (!(std::abs(lu(q, q)) > 1e-13 * big)) throw SingularMatrixError("Schur pivot", border_[q]);
  xb_.resize(m);
}

const std::vector<int>& BorderedBandSolver::borderUnknowns() const {
  return fallbackActive_ || !factored_ ? noBorder() : border_;
}

bool BorderedBandSolver::replaceBorder(const double* columns, int nq) {
  require(!fallbackActive_ && factored_, "BorderedBandSolver::replaceBorder without a factorization of its own");
  const int ni = static_cast<int>(interior_.size()), m = st_.border, n = st_.n;
  for (int q = 0; q < m; ++q) {
    const double* c = columns + static_cast<std::ptrdiff_t>(q) * n;
    const bool coordinate = border_[q] < nq;  // its row is the column's transpose
    for (int p = 0; p < ni; ++p) {
      const int i = interior_[p];
      AIB_(p, q) = c[i];
      if (coordinate && i < nq) ABI_(q, p) = c[i];
    }
    for (int r = 0; r < m; ++r) ABB_(r, q) = c[border_[r]];
  }
  try {
    formSchur();
  } catch (const SingularMatrixError&) {
    factored_ = false;  // refuses to solve until factorized again
    return false;
  }
  return true;
}

void BorderedBandSolver::solve(double* b) {
  if (fallbackActive_) {
    fallback_->solve(b);
    return;
  }
  require(factored_, "BorderedBandSolver::solve before factorize (or after a border that made it singular)");
  const int ni = static_cast<int>(interior_.size()), m = st_.border;
  for (int p = 0; p < ni; ++p) y_[p] = b[interior_[p]];
  blocks_.solve(y_.data());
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
  return {0.5 * st_.interiorCost + m * m, 0.5 * st_.interiorCost + ni * m};
}

int BorderedBandSolver::determinantSign() const {
  if (fallbackActive_) return fallback_->determinantSign();
  require(count_ > 0, "BorderedBandSolver::determinantSign before factorize");
  // A symmetric permutation keeps det A = det A_II · det S.
  int sign = blocks_.determinantSign();
  if (st_.border > 0 && schur_.determinant() < 0) sign = -sign;
  return sign;
}

namespace {

// LinearSolverKind::Auto: KLU for the first factorization of a pattern; then the
// bordered blocks if the pattern has that shape (BorderedBandSolver::pays) and one of
// their solves costs at most 1.5 times the entries of KLU's factors. Measured (bench
// BM_LinearSolve): the blocks take 0.52–0.57 ns per multiply-add, KLU 1.37–1.45 ns per
// factor entry, so the blocks win up to a ratio of about 2.5. Deterministic: the choice
// depends on the pattern and KLU's first factors only.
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
    if (!BorderedBandSolver::pays(s) || s.solveCost() > 1.5 * (f.nnzL + f.nnzU)) return;
    auto band = std::make_unique<BorderedBandSolver>();
    band->analyze(A);
    band->factorize(A);
    chosen_ = std::move(band);
  }
  void solve(double* b) override { chosen_->solve(b); }
  FactorSize factorSize() const override { return chosen_ ? chosen_->factorSize() : FactorSize{}; }
  int determinantSign() const override { return chosen_->determinantSign(); }
  const std::vector<int>& borderUnknowns() const override { return chosen_ ? chosen_->borderUnknowns() : noBorder(); }
  bool replaceBorder(const double* columns, int nq) override { return chosen_->replaceBorder(columns, nq); }

 private:
  std::unique_ptr<LinearSolver> chosen_;
  bool decided_ = false;
};

}  // namespace

std::unique_ptr<LinearSolver> makeAutoLinearSolver() { return std::make_unique<AutoLinearSolver>(); }

}  // namespace slidebeam
