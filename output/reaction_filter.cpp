#include "output/reaction_filter.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>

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
  // (T-33a) as a 5 × 5 system. Times relative to the newest state, in units of the span,
  // keep it well conditioned for any step size.
  Eigen::Matrix<double, kPoints, kPoints> A;
  Eigen::Matrix<double, kPoints, 1> b = Eigen::Matrix<double, kPoints, 1>::Zero();
  const double span = t[0] - t[kPoints - 1];
  for (int k = 0; k < kPoints; ++k) {
    const double tau = (t[k] - t[0]) / span, sign = k % 2 ? -1.0 : 1.0;
    A(0, k) = 1.0;
    A(1, k) = tau;
    A(2, k) = tau * tau;
    A(3, k) = sign;
    A(4, k) = sign * k;
  }
  b[0] = 1.0;
  const Eigen::Matrix<double, kPoints, 1> w = A.fullPivLu().solve(b);
  return {w.data(), w.data() + kPoints};
}

bool ReactionFilter::filtered(std::vector<double>& out) const {
  if (!ready()) return false;
  double t[kPoints];
  const std::vector<double>* v[kPoints];
  for (int k = 0; k < kPoints; ++k) {
    const int i = (head_ - k + kPoints) % kPoints;
    t[k] = t_[i];
    v[k] = &v_[i];
  }
  bool same = w_.size() == kPoints;
  for (int k = 0; k < kPoints; ++k) {
    const double tau = (t[k] - t[0]) / (t[0] - t[kPoints - 1]);
    same = same && std::abs(tau - tau_[k]) <= 1e-12;
    tau_[k] = tau;
  }
  if (!same) w_ = weights(t);
  const std::vector<double>& w = w_;
  out = *v[0];
  for (std::size_t j = 0; j < out.size(); ++j) {
    double sum = 0.0;
    bool finite = true;
    for (int k = 0; k < kPoints; ++k) {
      const double x = j < v[k]->size() ? (*v[k])[j] : std::numeric_limits<double>::quiet_NaN();
      finite = finite && std::isfinite(x);
      sum += w[k] * x;
    }
    if (finite) out[j] = sum;
  }
  return true;
}

}  // namespace slidebeam
