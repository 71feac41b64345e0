#include "solvers/step_predictor.h"

#include <algorithm>

#include "core/errors.h"

namespace slidebeam {

namespace {

// A higher-order extrapolation replaces a lower one only when it would have missed the
// last step by a third or less (T-56): it amplifies the accepted iterates' errors more
// (Σ|c_k| = 2.5 and 5 against 1), and its advantage of one step need not carry to the next.
constexpr double kHigherOrderMargin = 3.0;

// Σ_k c_k v_k over the extrapolation's depth, as one expression per depth (vectorized).
template <class Out>
void combine(const StepExtrapolation& e, const Eigen::VectorXd* v, Out&& out) {
  const double* c = e.weights;
  switch (e.depth) {
    case 1: out = c[0] * v[0]; break;
    case 2: out = c[0] * v[0] + c[1] * v[1]; break;
    case 3: out = c[0] * v[0] + c[1] * v[1] + c[2] * v[2]; break;
    default: out = c[0] * v[0] + c[1] * v[1] + c[2] * v[2] + c[3] * v[3]; break;
  }
}

}  // namespace

StepPredictor::StepPredictor(int maxExtrapolation) : max_(maxExtrapolation) {
  require(maxExtrapolation >= 1 && maxExtrapolation <= kStepExtrapolations,
          "StepPredictor: maxExtrapolation must be in [1, " + std::to_string(kStepExtrapolations) + "]");
}

void StepPredictor::start(const Eigen::VectorXd& a, const Eigen::VectorXd& lambda) {
  history_[0] = a;
  lambdas_[0] = lambda;
  forget();
}

void StepPredictor::forget() {
  known_ = 1;
  choice_ = 0;
}

void StepPredictor::guess(Eigen::VectorXd& a, Eigen::VectorXd& lambda) const {
  const StepExtrapolation& e = kStepExtrapolation[choice_];
  combine(e, history_, a);  // (an assignment: resizes a)
  // The multipliers follow the same extrapolation; "none" (a_n pointed the wrong way)
  // holds them.
  if (e.weights[0] < 0)
    lambda = lambdas_[0];
  else
    combine(e, lambdas_, lambda);
}

void StepPredictor::accept(Eigen::VectorXd& a, const Eigen::VectorXd& lambda, const Eigen::VectorXd& q,
                           const NewtonOptions& o) {
  // The miss of each extrapolation the history allows, in tolerances of the increment
  // norm (T-35): |a_{n+1} − Σ c_k a_{n−k}| h²β against atol + rtol |q|; h²β is common to
  // all and left out of the comparison.
  const auto tol = toleratedError(o, q.head(a.size()).array());
  int best = 0;
  double bestMiss = 0;
  Eigen::VectorXd& guessed = scratch_;
  guessed.resize(a.size());
  // (No free coordinate: nothing to judge, and the maximum of no entries is undefined.)
  for (int k = 0; a.size() > 0 && k < max_ && kStepExtrapolation[k].depth <= known_; ++k) {
    combine(kStepExtrapolation[k], history_, guessed);
    const double miss = ((a - guessed).array() / tol).abs().maxCoeff();
    if (k == 0 || miss * (k >= 2 ? kHigherOrderMargin : 1.0) < bestMiss) {
      best = k;
      bestMiss = miss;
    }
  }
  choice_ = best;
  // Shift: a_{n+1} becomes history_[0]; `a` receives the storage of the oldest entry.
  std::swap(a, history_[3]);
  std::rotate(history_, history_ + 3, history_ + 4);
  lambdas_[3] = lambda;
  std::rotate(lambdas_, lambdas_ + 3, lambdas_ + 4);
  known_ = std::min(known_ + 1, 4);
}

}  // namespace slidebeam
