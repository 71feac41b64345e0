#include "output/reaction_filter.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace slidebeam {

void ReactionFilter::record(double t, const std::vector<double>& raw) {
  if (n_ > 0 && t == t_[head_]) {
    v_[head_] = raw;
    return;
  }
  head_ = (head_ + 1) % kPoints;
  t_[head_] = t;
  v_[head_] = raw;
  n_ = std::min(n_ + 1, kPoints);
}

std::vector<double> ReactionFilter::weights(const double* t) {
  double tau[kPoints];
  relativeTimes(t, tau);
  return weightsAt(tau);
}

void ReactionFilter::relativeTimes(const double* t, double* tau) {
  // Relative to the newest state, in units of the span: the system below is then well
  // conditioned for any step size.
  const double span = t[0] - t[kPoints - 1];
  for (int k = 0; k < kPoints; ++k) tau[k] = (t[k] - t[0]) / span;
}

std::vector<double> ReactionFilter::weightsAt(const double* tau) {
  // (T-33a) as a 5 × 5 system.
  Eigen::Matrix<double, kPoints, kPoints> A;
  Eigen::Matrix<double, kPoints, 1> b = Eigen::Matrix<double, kPoints, 1>::Zero();
  for (int k = 0; k < kPoints; ++k) {
    const double sign = k % 2 ? -1.0 : 1.0;
    A(0, k) = 1.0;
    A(1, k) = tau[k];
    A(2, k) = tau[k] * tau[k];
    A(3, k) = sign;
    A(4, k) = sign * k;
  }
  b[0] = 1.0;
  const Eigen::Matrix<double, kPoints, 1> w = A.fullPivLu().solve(b);
  return {w.data(), w.data() + kPoints};
}

bool ReactionFilter::filtered(std::vector<double>& out) const {
  if (!ready()) return false;
  double t[kPoints], tau[kPoints];
  const std::vector<double>* v[kPoints];
  for (int k = 0; k < kPoints; ++k) {
    const int i = (head_ - k + kPoints) % kPoints;
    t[k] = t_[i];
    v[k] = &v_[i];
  }
  relativeTimes(t, tau);
  // Equal steps give the same relative times every state: the weights are reused.
  bool same = w_.size() == kPoints;
  for (int k = 0; k < kPoints; ++k) same = same && std::abs(tau[k] - tau_[k]) <= 1e-12;
  if (!same) {
    std::copy(tau, tau + kPoints, tau_);
    w_ = weightsAt(tau);
  }
  out = *v[0];
  for (std::size_t j = 0; j < out.size(); ++j) {  // every state holds the same columns
    double sum = 0.0;
    bool finite = true;
    for (int k = 0; k < kPoints; ++k) {
      const double x = (*v[k])[j];
      finite = finite && std::isfinite(x);
      sum += w_[k] * x;
    }
    if (finite) out[j] = sum;
  }
  return true;
}

}  // namespace slidebeam
