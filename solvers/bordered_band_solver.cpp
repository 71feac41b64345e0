#include "solvers/bordered_band_solver.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace slidebeam {

namespace {

// Lists of integers, one per owner, in two flat arrays (compressed rows): a pattern of
// millions of unknowns makes no allocation per unknown.
struct FlatLists {
  std::vector<int> start, items;  // list i is items[start[i] … start[i + 1])
  int size(int i) const { return start[i + 1] - start[i]; }
  const int* begin(int i) const { return items.data() + start[i]; }
  const int* end(int i) const { return items.data() + start[i + 1]; }
  /// From (owner, item) pairs given twice by `pairs(emit)`: once to count, once to fill.
  /// The items of a list keep the order in which they were emitted.
  template <class Pairs>
  static FlatLists build(int owners, const Pairs& pairs) {
    FlatLists f;
    f.start.assign(owners + 1, 0);
    pairs([&](int owner, int) { ++f.start[owner + 1]; });
    std::partial_sum(f.start.begin(), f.start.end(), f.start.begin());
    f.items.resize(f.start[owners]);
    std::vector<int> next(f.start.begin(), f.start.end() - 1);
    pairs([&](int owner, int item) { f.items[next[owner]++] = item; });
    return f;
  }
  /// Every list sorted, without repeats.
  void sortUnique() {
    int out = 0;
    for (std::size_t i = 0; i + 1 < start.size(); ++i) {
      int* b = items.data() + start[i];
      int* e = items.data() + start[i + 1];
      std::sort(b, e);
      e = std::unique(b, e);
      start[i] = out;
      for (int* k = b; k != e; ++k) items[out++] = *k;
    }
    start.back() = out;
    items.resize(out);
  }
};

}  // namespace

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
    std::vector<char> hasDiagonal(n, 0);
    for (int j = 0; j < n; ++j)
      for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k)
        if (A.rowIdx[k] == j) hasDiagonal[j] = A.values.empty() || A.values[k] != 0.0;
    FlatLists adj = FlatLists::build(n, [&](auto emit) {
      for (int j = 0; j < n; ++j)
        for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k)
          if (const int i = A.rowIdx[k]; i != j) {
            emit(i, j);
            emit(j, i);
          }
    });
    adj.sortUnique();
    std::vector<int> degree(n);
    for (int i = 0; i < n; ++i) degree[i] = adj.size(i);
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
      for (const int* j = adj.begin(i); j != adj.end(i); ++j)
        if (!isBorder[*j] && hasDiagonal[*j]) {
          carrier[i] = *j;
          break;
        }
    }
    // The carriers' graph: what each carries, in increasing order, and its neighbours.
    const FlatLists carried = FlatLists::build(n, [&](auto emit) {
      for (int i = 0; i < n; ++i)
        if (!isBorder[i]) emit(carrier[i], i);
    });
    FlatLists links = FlatLists::build(n, [&](auto emit) {
      for (int i = 0; i < n; ++i) {
        if (isBorder[i]) continue;
        for (const int* j = adj.begin(i); j != adj.end(i); ++j)
          if (!isBorder[*j] && carrier[*j] != carrier[i]) emit(carrier[i], carrier[*j]);
      }
    });
    links.sortUnique();
    std::vector<char> seen(n, 0);
    std::vector<int> level(n, -1), reached, bucket;
    // Breadth-first search over the carriers from `start`: visit order and levels.
    auto bfs = [&](int start, int firstLevel) {
      reached.assign(1, start);
      seen[start] = 1;
      level[start] = firstLevel;
      for (std::size_t h = 0; h < reached.size(); ++h)
        for (const int* j = links.begin(reached[h]); j != links.end(reached[h]); ++j)
          if (!seen[*j]) {
            seen[*j] = 1;
            level[*j] = level[reached[h]] + 1;
            reached.push_back(*j);
          }
    };
    int levels = 0;
    for (int s = 0; s < n; ++s) {
      if (isBorder[s] || carrier[s] != s || seen[s]) continue;
      bfs(s, 0);  // the last carrier reached is far from s: start again from there
      for (int v : reached) seen[v] = 0;
      bfs(reached.back(), levels);
      const int last = level[reached.back()];
      // The component's unknowns level by level, each level in the order reached (a
      // counting sort by level).
      levelSizes.resize(last + 1, 0);
      for (int v : reached) levelSizes[level[v]] += carried.size(v);
      bucket.assign(last + 2 - levels, 0);
      for (int k = levels; k <= last; ++k) bucket[k - levels + 1] = bucket[k - levels] + levelSizes[k];
      const std::size_t first = interior.size();
      interior.resize(first + bucket.back());
      for (int v : reached)
        for (const int* i = carried.begin(v); i != carried.end(v); ++i)
          interior[first + bucket[level[v] - levels]++] = *i;
      levels = last + 1;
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

void BorderedBandSolver::analyze(const CscMatrix& A) { analyze(A, Ordering(A)); }

std::unique_ptr<BorderedBandSolver> BorderedBandSolver::analyzedIf(
    const CscMatrix& A, const std::function<bool(const Structure&)>& accept) {
  Ordering o(A);
  if (!accept(o.st)) return nullptr;
  auto solver = std::make_unique<BorderedBandSolver>();
  solver->analyze(A, std::move(o));
  return solver;
}

void BorderedBandSolver::analyze(const CscMatrix& A, Ordering&& o) {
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

// LinearSolverKind::Auto: the bordered blocks if the pattern has that shape
// (BorderedBandSolver::pays) and one of their solves costs at most 1.5 times the entries
// of KLU's factors, else KLU. Measured (bench BM_LinearSolve): the blocks take 0.52–0.57 ns
// per multiply-add, KLU 1.37–1.45 ns per factor entry, so the blocks win up to a ratio of
// about 2.5. KLU's factors hold at least the entries of A (its L and U contain the
// pattern of each diagonal block of its block triangular form, and a solve also touches
// the entries between the blocks), so blocks within 1.5 nnz(A) are chosen without
// asking KLU: a chain of millions of unknowns then never waits for KLU's ordering (AMD
// over 3·10⁷ unknowns takes minutes, and no step comes to honour an interrupt). Only
// otherwise does KLU order and factor the first matrix to decide. Deterministic: the
// choice depends on the pattern and KLU's first factors only.
class AutoLinearSolver final : public LinearSolver {
 public:
  void analyze(const CscMatrix&) override { chosen_.reset(); }
  void factorize(const CscMatrix& A) override {
    ++count_;
    if (!chosen_ && choose(A)) return;  // the first matrix of a pattern
    chosen_->factorize(A);
  }
  void solve(double* b) override { factored().solve(b); }
  FactorSize factorSize() const override { return chosen_ ? chosen_->factorSize() : FactorSize{}; }
  int determinantSign() const override { return factored().determinantSign(); }
  const std::vector<int>& borderUnknowns() const override { return chosen_ ? chosen_->borderUnknowns() : noBorder(); }
  bool replaceBorder(const double* columns, int nq) override { return factored().replaceBorder(columns, nq); }

 private:
  LinearSolver& factored() const {
    require(chosen_ != nullptr, "AutoLinearSolver: solve before factorize");
    return *chosen_;
  }
  /// Sets chosen_ for the pattern of A; true if it has already factorized A.
  bool choose(const CscMatrix& A) {
    std::unique_ptr<LinearSolver> klu;
    auto analyzedKlu = [&] {
      klu = makeLinearSolver(LinearSolverKind::Klu);
      klu->analyze(A);
    };
    auto blocksPay = [&](const BorderedBandSolver::Structure& s) {
      if (!BorderedBandSolver::pays(s)) return false;
      if (s.solveCost() <= 1.5 * static_cast<double>(A.rowIdx.size())) return true;
      analyzedKlu();
      klu->factorize(A);
      const FactorSize f = klu->factorSize();
      return s.solveCost() <= 1.5 * (f.nnzL + f.nnzU);
    };
    chosen_ = BorderedBandSolver::analyzedIf(A, blocksPay);
    if (chosen_) return false;
    const bool factorized = klu != nullptr;
    if (!factorized) analyzedKlu();
    chosen_ = std::move(klu);
    return factorized;
  }

  std::unique_ptr<LinearSolver> chosen_;
};

}  // namespace

std::unique_ptr<LinearSolver> makeAutoLinearSolver() { return std::make_unique<AutoLinearSolver>(); }

}  // namespace slidebeam
