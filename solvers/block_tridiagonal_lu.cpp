#include "solvers/block_tridiagonal_lu.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/errors.h"

namespace slidebeam {

void BlockTridiagonalLU::setLevels(const std::vector<int>& sizes) {
  sizes_ = sizes;
  const int m = levels();
  start_.assign(m + 1, 0);
  base_.assign(m + 1, 0);
  maxSize_ = 0;
  for (int k = 0; k < m; ++k) {
    require(sizes_[k] > 0, "BlockTridiagonalLU: a level without unknowns");
    start_[k + 1] = start_[k] + sizes_[k];
    base_[k + 1] = base_[k] + sizes_[k] * (size(k - 1) + sizes_[k] + size(k + 1));
    maxSize_ = std::max(maxSize_, sizes_[k]);
  }
  levelOf_.resize(start_[m]);
  for (int k = 0; k < m; ++k) std::fill(levelOf_.begin() + start_[k], levelOf_.begin() + start_[k + 1], k);
  values_.assign(base_[m], 0.0);
  work_.assign(static_cast<std::size_t>(2) * maxSize_, 0.0);
  perm_.assign(start_[m], 0);
  invDiag_.assign(start_[m], 0.0);
  rowTiny_.assign(maxSize_, 0.0);
}

int BlockTridiagonalLU::offsetOf(int i, int j) const {
  const int li = levelOf_[i], lj = levelOf_[j];
  const int s = sizes_[li], p = size(li - 1), r = i - start_[li], c = j - start_[lj];
  if (lj == li - 1) return base_[li] + r * p + c;
  if (lj == li) return base_[li] + s * p + r * s + c;
  if (lj == li + 1) return base_[li] + s * p + s * s + r * size(li + 1) + c;
  return -1;
}

void BlockTridiagonalLU::clear() { std::fill(values_.begin(), values_.end(), 0.0); }

namespace {

// x = D⁻¹ v from D's in-place LU (P D = L U, unit L below the diagonal, 1/U_rr apart):
// backward stable, unlike a product with an explicitly inverted block (a stiffness
// block mixing EA/h and EI/h has a condition number of 10⁶ and more).
template <int S>
inline void luSolve(int s, const double* lu, const int* perm, const double* invDiag, const double* v, double* x) {
  const int n = S ? S : s;
  for (int r = 0; r < n; ++r) {
    double y = v[perm[r]];
    for (int c = 0; c < r; ++c) y -= lu[r * n + c] * x[c];
    x[r] = y;
  }
  for (int r = n - 1; r >= 0; --r) {
    double y = x[r];
    for (int c = r + 1; c < n; ++c) y -= lu[r * n + c] * x[c];
    x[r] = y * invDiag[r];
  }
}

// Dispatch on the two sizes: 1 … 4 fixed (a node's coordinates, with or without its
// multipliers; 1 on a rod whose nodes keep only u1), anything else at run time.
template <template <int, int> class Kernel, int A, class... Args>
void bySecondSize(int a, int b, Args... args) {
  switch (b) {
    case 1: return Kernel<A, 1>::run(a, b, args...);
    case 2: return Kernel<A, 2>::run(a, b, args...);
    case 3: return Kernel<A, 3>::run(a, b, args...);
    case 4: return Kernel<A, 4>::run(a, b, args...);
    default: return Kernel<0, 0>::run(a, b, args...);
  }
}
template <template <int, int> class Kernel, class... Args>
void bySizes(int a, int b, Args... args) {
  switch (a) {
    case 1: return bySecondSize<Kernel, 1>(a, b, args...);
    case 2: return bySecondSize<Kernel, 2>(a, b, args...);
    case 3: return bySecondSize<Kernel, 3>(a, b, args...);
    case 4: return bySecondSize<Kernel, 4>(a, b, args...);
    default: return Kernel<0, 0>::run(a, b, args...);
  }
}

// One level of the factorization (the comment of the header): the rows' own scales, D_k's
// update by the previous level's G, its LU with partial pivoting, and F_k, G_k solved
// through it. The sizes s, p of the level and the one before fixed at compile time as
// bySizes dispatches them (the loops unrolled), else (0) at run time; n, the next
// level's, counts columns only.
template <int S, int P>
struct FactorLevel {
  static void run(int s0, int p0, int n, double relativeTiny, double* lo, const double* gp, int o, int* perm,
                  double* invDiag, double* rowTiny, double* col, int* sign) {
    const int s = S ? S : s0, p = S ? P : p0;
    double* d = lo + s * p;
    double* g = d + s * s;
    for (int r = 0; r < s; ++r) {  // the rows' own scales, before D_k is updated
      double m = 0.0;
      for (int c = 0; c < p; ++c) m = std::max(m, std::abs(lo[r * p + c]));
      for (int c = 0; c < s; ++c) m = std::max(m, std::abs(d[r * s + c]));
      for (int c = 0; c < n; ++c) m = std::max(m, std::abs(g[r * n + c]));
      rowTiny[r] = relativeTiny * m;
    }
    if (p > 0)  // D_k = A_kk − A_k,k−1 G_k−1, G_k−1 being p × s
      for (int r = 0; r < s; ++r)
        for (int t = 0; t < p; ++t) {
          const double l = lo[r * p + t];
          if (l != 0.0)
            for (int c = 0; c < s; ++c) d[r * s + c] -= l * gp[t * s + c];
        }
    // LU of D_k in place with partial pivoting; perm[r] = the row of D_k now at r.
    for (int r = 0; r < s; ++r) perm[r] = r;
    for (int j = 0; j < s; ++j) {
      // Partial pivoting on the entries as they are (pivots measured against their rows'
      // scales left backward errors 50× larger on the stiff arch of the unit test).
      int piv = j;
      for (int r = j + 1; r < s; ++r)
        if (std::abs(d[r * s + j]) > std::abs(d[piv * s + j])) piv = r;
      if (!(std::abs(d[piv * s + j]) > rowTiny[perm[piv]])) throw SingularMatrixError("block pivot", o + perm[piv]);
      if (piv != j) {
        std::swap_ranges(d + j * s, d + j * s + s, d + piv * s);
        std::swap(perm[j], perm[piv]);
        *sign = -*sign;
      }
      if (d[j * s + j] < 0) *sign = -*sign;
      const double inv = 1.0 / d[j * s + j];
      invDiag[j] = inv;
      for (int r = j + 1; r < s; ++r) {
        const double l = d[r * s + j] * inv;
        d[r * s + j] = l;
        for (int c = j + 1; c < s; ++c) d[r * s + c] -= l * d[j * s + c];
      }
    }
    // F_k = D_k⁻¹ A_k,k−1 (s × p, over A_k,k−1) and G_k = D_k⁻¹ A_k,k+1 (s × n), column
    // by column through the LU.
    auto solveColumns = [&](double* m, int width) {
      for (int c = 0; c < width; ++c) {
        for (int r = 0; r < s; ++r) col[r] = m[r * width + c];
        luSolve<S>(s, d, perm, invDiag, col, col + s);
        for (int r = 0; r < s; ++r) m[r * width + c] = col[s + r];
      }
    };
    solveColumns(lo, p);
    solveColumns(g, n);
  }
};

}  // namespace

void BlockTridiagonalLU::factorize(double relativeTiny) {
  sign_ = 1;
  double* col = work_.data();  // a column of A_k,k+1 and its solution
  for (int k = 0; k < levels(); ++k) {
    const int s = sizes_[k], p = size(k - 1), n = size(k + 1), o = start_[k];
    double* lo = &values_[base_[k]];
    const double* gp = p > 0 ? &values_[base_[k - 1]] + p * (size(k - 2) + p) : nullptr;
    int* perm = &perm_[o];
    double* invDiag = &invDiag_[o];
    bySizes<FactorLevel>(s, p, n, relativeTiny, lo, gp, o, perm, invDiag, rowTiny_.data(), col, &sign_);
  }
}

namespace {

// One level of the forward solve, w_k = D_k⁻¹ b_k − F_k w_k−1, and of the backward
// solve, x_k −= G_k x_k+1; sizes fixed at compile time as bySizes dispatches them (the
// loops unrolled: twice as fast as with sizes known at run time), else at run time.
template <int S, int P>
void forwardLevel(int s, int p, const double* f, const double* lu, const int* perm, const double* invDiag, double* bk,
                  const double* wp) {
  // D_k⁻¹ b_k does not depend on the previous level: only the product with F_k waits for
  // it, so the chain from level to level is one small product long.
  constexpr int maxS = S ? S : BlockTridiagonalLU::kMaxLevelSize;
  const int ns = S ? S : s, np = S ? P : p;
  double c[maxS];
  luSolve<S>(ns, lu, perm, invDiag, bk, c);
  for (int r = 0; r < ns; ++r) {
    double v = c[r];
    for (int j = 0; j < np; ++j) v -= f[r * np + j] * wp[j];
    bk[r] = v;
  }
}

template <int S, int N>
void backwardLevel(int s, int n, const double* g, double* bk, const double* xn) {
  const int ns = S ? S : s, nn = S ? N : n;
  for (int r = 0; r < ns; ++r) {
    double v = 0.0;
    for (int c = 0; c < nn; ++c) v += g[r * nn + c] * xn[c];
    bk[r] -= v;
  }
}

template <int S, int P>
struct Forward {
  static void run(int s, int p, const double* lo, const double* lu, const int* perm, const double* invDiag, double* bk,
                  const double* wp) {
    forwardLevel<S, P>(s, p, lo, lu, perm, invDiag, bk, wp);
  }
};
template <int S, int N>
struct Backward {
  static void run(int s, int n, const double* g, double* bk, const double* xn) { backwardLevel<S, N>(s, n, g, bk, xn); }
};

}  // namespace

// A run of levels of S unknowns after a level of S (S = 3: a beam node's u1, u2, θ, the
// shape of most of a chain; S = 1: a rod whose nodes keep only u1): the arithmetic of
// forwardLevel<S, S> and backwardLevel<S, S>, with the neighbour's values carried in
// registers from level to level instead of stored and loaded again, which put a
// store-to-load forwarding on the chain between the levels. The order of the additions
// is the loops'; how the compiler fuses multiplies and adds may differ from theirs, so
// results agree to round-off, not bit for bit.
template <int S>
void BlockTridiagonalLU::forwardRun(int k0, int k1, double* b) const {
  double w[S];
  for (int j = 0; j < S; ++j) w[j] = b[start_[k0] - S + j];
  for (int k = k0; k < k1; ++k) {
    const double* f = &values_[base_[k]];
    double* bk = b + start_[k];
    double c[S];
    luSolve<S>(S, f + S * S, &perm_[start_[k]], &invDiag_[start_[k]], bk, c);
    for (int r = 0; r < S; ++r)
      for (int j = 0; j < S; ++j) c[r] -= f[r * S + j] * w[j];
    for (int r = 0; r < S; ++r) bk[r] = w[r] = c[r];
  }
}

template <int S>
void BlockTridiagonalLU::backwardRun(int k0, int k1, double* b) const {
  double x[S];
  for (int j = 0; j < S; ++j) x[j] = b[start_[k0 + 1] + j];
  for (int k = k0; k > k1; --k) {
    const double* g = &values_[base_[k]] + S * (size(k - 1) + S);
    double* bk = b + start_[k];
    double v[S];
    for (int r = 0; r < S; ++r) {
      double a = g[r * S] * x[0];
      for (int c = 1; c < S; ++c) a += g[r * S + c] * x[c];
      v[r] = bk[r] - a;
    }
    for (int r = 0; r < S; ++r) bk[r] = x[r] = v[r];
  }
}

void BlockTridiagonalLU::solve(double* b) const {
  require(maxSize_ <= kMaxLevelSize, "BlockTridiagonalLU::solve: levels of at most 64 unknowns");
  const int m = levels();
  // Levels of one, two or three unknowns next to one of the same size run together.
  auto runSize = [&](int k, int neighbour) {
    const int s = sizes_[k];
    return neighbour >= 0 && neighbour < m && sizes_[neighbour] == s && s <= 3 ? s : 0;
  };
  for (int k = 0; k < m;) {
    if (const int s = runSize(k, k - 1)) {
      int e = k + 1;
      while (e < m && sizes_[e] == s) ++e;
      if (s == 1) forwardRun<1>(k, e, b);
      if (s == 2) forwardRun<2>(k, e, b);
      if (s == 3) forwardRun<3>(k, e, b);
      k = e;
      continue;
    }
    const int s = sizes_[k], p = size(k - 1);
    const double* lo = &values_[base_[k]];
    double* bk = b + start_[k];
    bySizes<Forward>(s, p, lo, lo + s * p, &perm_[start_[k]], &invDiag_[start_[k]], bk, bk - p);
    ++k;
  }
  for (int k = m - 2; k >= 0;) {
    if (const int s = runSize(k, k + 1)) {
      int e = k - 1;
      while (e >= 0 && sizes_[e] == s) --e;  // the run k, k − 1, …, e + 1
      if (s == 1) backwardRun<1>(k, e, b);
      if (s == 2) backwardRun<2>(k, e, b);
      if (s == 3) backwardRun<3>(k, e, b);
      k = e;
      continue;
    }
    const int s = sizes_[k], n = sizes_[k + 1];
    bySizes<Backward>(s, n, &values_[base_[k]] + s * (size(k - 1) + s), b + start_[k], b + start_[k + 1]);
    --k;
  }
}

}  // namespace slidebeam
