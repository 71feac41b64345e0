// Helpers for scalar algebraic constraints C(x, t) = 0 enforced with a multiplier λ:
// residual rows r_x += λ ∂C/∂x and r_λ += C (docs/theory.md (T-23)). A constraint supplies
// a kernel computing C and ∂C/∂x for any scalar type; the tangent (including the
// geometric part λ ∂²C/∂x²) then follows by automatic differentiation.
//
// Local layout: N−1 coordinates followed by the multiplier; unused slots have index -1.
#pragma once
#include "core/autodiff.h"
#include "core/sparse_assembler.h"

namespace slidebeam {

/// Kernel concept: `template <class S> void operator()(const S* x, double t, S& C, S* dC) const`.
template <int N, class Kernel>
void rowResidual(const Kernel& k, const int* idx, const Eval& e, double* r) {
  double x[N], dC[N - 1], C;
  for (int i = 0; i < N; ++i) x[i] = idx[i] >= 0 ? e.z[idx[i]] : 0.0;
  k(x, e.t, C, dC);
  const double lam = x[N - 1];
  for (int i = 0; i < N - 1; ++i)
    if (idx[i] >= 0) r[idx[i]] += lam * dC[i];
  r[idx[N - 1]] += C;
}

/// The row's tangent into `block`. A block declared Shape::Arrow is a linear row (no
/// geometric part): its gradient row and column are ∂C/∂x itself, from the kernel in
/// double precision, without differentiating it.
template <int N, class Kernel>
void rowJacobian(const Kernel& k, const int* idx, const Eval& e, const JacobianCoefficients& c, BlockId block,
                 SparseAssembler& J) {
  if (c.k == 0.0) return;
  double x[N], zero[N] = {0}, Je[N * N];
  for (int i = 0; i < N; ++i) x[i] = idx[i] >= 0 ? e.z[idx[i]] : 0.0;
  if (block.arrow) {
    double C, dC[N - 1], v[2 * (N - 1)];
    int at[2 * (N - 1)];
    k(x, e.t, C, dC);
    for (int i = 0; i < N - 1; ++i) {
      at[2 * i] = (N - 1) + N * i;      // row of C, column x_i (column-major)
      at[2 * i + 1] = i + N * (N - 1);  // row x_i, column λ
      v[2 * i] = v[2 * i + 1] = c.k * dC[i];
    }
    J.addEntries(block, std::span<const int>(at, 2 * (N - 1)), v);
    return;
  }
  localJacobian<N>(
      x, zero, zero, c,
      [&](const auto* q, const auto*, const auto*, auto* r) {
        using S = std::remove_cv_t<std::remove_reference_t<decltype(q[0])>>;
        S C, dC[N - 1];
        k(q, e.t, C, dC);
        for (int i = 0; i < N - 1; ++i) r[i] += q[N - 1] * dC[i];
        r[N - 1] += C;
      },
      Je);
  J.add(block, Je);
}

}  // namespace slidebeam
