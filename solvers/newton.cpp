#include "solvers/newton.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace slidebeam {
namespace {
// SLIDEBEAM_DEBUG_NEWTON=1 prints every iteration, new matrix and renewed border.
const bool debug = std::getenv("SLIDEBEAM_DEBUG_NEWTON") != nullptr;
}  // namespace

NewtonSolver::NewtonSolver(NewtonOptions opt, LinearSolverKind kind)
    : opt_(opt),
      linear_(makeLinearSolver(kind)),
      audit_(opt.auditAcceptance || std::getenv("SLIDEBEAM_AUDIT_NEWTON")) {}

double incrementNorm(const NewtonOptions& o, const Eigen::VectorXd& dx, const Eigen::VectorXd& x, int nq) {
  // Array expressions (vectorized; the loop with its division was 5 % of a cantilever's run).
  if (!allFinite(dx)) return std::numeric_limits<double>::quiet_NaN();
  if (nq == 0) return 0.0;
  return (dx.head(nq).array().abs() / toleratedError(o, x.head(nq).array())).maxCoeff();
}

double NewtonSolver::norm(const Eigen::VectorXd& dx, const Eigen::VectorXd& x, int nq) const {
  return incrementNorm(opt_, dx, x, nq);
}

void NewtonSolver::refresh(NonlinearProblem& p, const Eigen::VectorXd& x) {
  if (debug) std::fprintf(stderr, "  new iteration matrix\n");
  const CscMatrix& J = p.jacobian(x);
  if (!analyzed_) {
    linear_->analyze(J);
    analyzed_ = true;
    findDenseRows(J, p.numCoordinates());  // the pattern is this solver's for its lifetime
  }
  linear_->factorize(J);
  equationScales(J, p.numCoordinates());
  if (opt_.residualTest) estimateAmplification(x, p.numCoordinates());
  ++stats_.jacobians;
  rentPaid_ = 0.0;
  haveMatrix_ = true;
  fresh_ = true;
  refreshNext_ = borderNext_ = false;
}

// (T-65): the columns of the border unknowns by forward differences of the residual, the
// step √ε times the coordinate's magnitude (at least the model's size, the largest
// coordinate), which balances truncation against round-off.
bool NewtonSolver::renewBorder(NonlinearProblem& p, const Eigen::VectorXd& x) {
  const std::vector<int>& border = linear_->borderUnknowns();
  if (border.empty()) return false;
  const int n = static_cast<int>(x.size()), nq = p.numCoordinates();
  const double size = nq ? x.head(nq).cwiseAbs().maxCoeff() : 0.0;
  borderCols_.resize(border.size() * static_cast<std::size_t>(n));
  xp_ = x;
  for (std::size_t q = 0; q < border.size(); ++q) {
    const int j = border[q];
    const double h = 1.4901161193847656e-8 * std::max({std::abs(x[j]), size, 1e-300});
    xp_[j] = x[j] + h;
    const double step = xp_[j] - x[j];  // the step the coordinates hold
    p.residual(xp_, rp_);
    ++stats_.residuals;
    xp_[j] = x[j];
    Eigen::Map<Eigen::VectorXd>(borderCols_.data() + q * n, n) = (rp_ - r_) / step;
  }
  ++stats_.borderUpdates;
  return linear_->replaceBorder(borderCols_.data(), nq);
}

void NewtonSolver::equationScales(const CscMatrix& J, int nq) {
  // |J| over the coordinate columns, kept with the factorization it belongs to.
  absJ_.n = std::min(nq, J.n);
  absJ_.colPtr.assign(J.colPtr.begin(), J.colPtr.begin() + absJ_.n + 1);
  absJ_.rowIdx.assign(J.rowIdx.begin(), J.rowIdx.begin() + J.colPtr[absJ_.n]);
  absJ_.values.resize(absJ_.rowIdx.size());
  for (std::size_t k = 0; k < absJ_.values.size(); ++k) absJ_.values[k] = std::abs(J.values[k]);
  rows_ = J.n;
  eqScale_.resize(0);  // formed again from the new matrix
}

// (T-57a): the coordinate rows with far more entries than a node's (at least 24, and four
// times the median), the equations of the free boundaries (T-14), which sum the terms of
// whole domains. At most 16, those with the most entries.
void NewtonSolver::findDenseRows(const CscMatrix& J, int nq) {
  constexpr int kMaxDenseRows = 16, kMinEntries = 24;
  const int rows = std::min(nq, J.n);  // coordinate rows, counted over the coordinate columns
  std::vector<int> count(rows, 0);
  for (int k = 0; k < J.colPtr[rows]; ++k)
    if (J.rowIdx[k] < rows) ++count[J.rowIdx[k]];
  denseRows_.clear();
  if (rows == 0) return;
  std::vector<int> sorted(count);
  std::nth_element(sorted.begin(), sorted.begin() + rows / 2, sorted.end());
  const int threshold = std::max(kMinEntries, 4 * sorted[rows / 2]);
  for (int i = 0; i < rows; ++i)
    if (count[i] >= threshold) denseRows_.push_back(i);
  if (static_cast<int>(denseRows_.size()) > kMaxDenseRows) {
    std::partial_sort(denseRows_.begin(), denseRows_.begin() + kMaxDenseRows, denseRows_.end(),
                      [&](int a, int b) { return count[a] > count[b]; });
    denseRows_.resize(kMaxDenseRows);
  }
}

bool NewtonSolver::weightsMoved(const Eigen::VectorXd& x) const {
  // |w(x) − w(x_s)| ≤ rtol |x − x_s|: an O(n) bound instead of the O(nnz) product, against
  // the weights w(x_s) the scales were formed with.
  // As one vectorized maximum against the moves 0.1 w/rtol precomputed with the scales
  // (Eigen's any() stops early but compares one entry at a time).
  if (!(opt_.rtol > 0)) return false;  // w does not depend on x
  return ((x.head(absJ_.n) - scaleAt_).array().abs() - scaleMove_.array()).maxCoeff() > 0.0;
}

void NewtonSolver::formScales(const Eigen::VectorXd& x) {
  // (T-57): R_i = Σ_j |J_ij| w_j with the weights of the increment norm at x, the
  // residual of row i that coordinate errors of the tolerated size produce at most;
  // formed with each new matrix and again when the weights have moved by 10 % since
  // (between the steps of a smooth motion they move by far less).
  if (eqScale_.size() == rows_ && !weightsMoved(x)) return;
  eqScale_.setZero(rows_);
  scaleAt_ = x.head(absJ_.n);
  scaleMove_.resize(absJ_.n);
  for (int j = 0; j < absJ_.n; ++j) {
    const double w = toleratedError(opt_, x[j]);
    scaleMove_[j] = 0.1 * w / opt_.rtol;
    for (int k = absJ_.colPtr[j]; k < absJ_.colPtr[j + 1]; ++k) eqScale_[absJ_.rowIdx[k]] += absJ_.values[k] * w;
  }
  // 1/R once per scale, so that each iteration multiplies (one pass) instead of dividing.
  zeroScale_ = !(eqScale_.array() > 0).all();
  inverseScale_ = eqScale_.array().max(std::numeric_limits<double>::min()).inverse().matrix();
  residualFloor_ = -1.0;  // formed when first asked for
}

// (T-57), γ_J: the samples ‖Δ‖/ρ of the iterations see only the directions their
// residuals happen to take. A direction that the rows hardly resist (a node's u1 against
// the free boundary X at a spatially fixed section: moving both leaves the material
// point in place) has a residual far below R and an increment of the tolerated size, and
// the samples miss it. Power iteration on A = W⁻¹ J⁻¹ diag(R) finds it: each solve maps
// a residual pattern of scaled size 1 to an increment whose size in tolerances is a
// lower bound of ‖A‖∞, and whose pattern, in tolerances, is the next residual pattern
// (coordinate rows; the constraint rows take part only in the first, random pattern).
// The vector is kept between matrices (they change slowly): after the first matrix one
// step continues the iteration.
void NewtonSolver::estimateAmplification(const Eigen::VectorXd& x, int nq) {
  gammaMatrix_ = 0.0;
  denseGain_.clear();
  if (rows_ != x.size() || nq == 0) return;
  formScales(x);
  int steps = 1;
  if (powerIn_.size() != rows_ || !(powerIn_.head(nq).cwiseAbs().maxCoeff() > 0)) {
    powerIn_.resize(rows_);  // a fixed pseudo-random ±1 pattern (Knuth's multiplicative hash)
    for (int i = 0; i < rows_; ++i) powerIn_[i] = (static_cast<unsigned>(i) * 2654435761u) & 0x10000u ? 1.0 : -1.0;
    steps = 3;
  }
  for (int k = 0; k < steps; ++k) {
    powerOut_ = eqScale_.cwiseProduct(powerIn_);  // scaled residual max |powerIn_| = 1
    linear_->solve(powerOut_.data());
    const double a = incrementNorm(opt_, powerOut_, x, nq);
    if (!(a > 0) || !std::isfinite(a)) {
      powerIn_.resize(0);
      return;
    }
    gammaMatrix_ = std::max(gammaMatrix_, a);
    powerIn_.head(nq) = powerOut_.head(nq).array() / (toleratedError(opt_, x.head(nq).array()) * a);
    powerIn_.tail(rows_ - nq).setZero();
  }
  // g_i: a unit scaled residual in one dense row alone, the equation of a free boundary
  // (T-14). Its direction is the one the iterated pattern misses where J is far from
  // normal (the moving beam's mid-span boundary: 158 by the iteration, 1 160 along its
  // row); the estimate (T-57a) weighs each dense row's residual with its own g_i.
  for (int i : denseRows_) {
    probe_.setZero(rows_);
    probe_[i] = eqScale_[i];
    linear_->solve(probe_.data());
    const double a = incrementNorm(opt_, probe_, x, nq);
    denseGain_.push_back(std::isfinite(a) ? a : std::numeric_limits<double>::infinity());
  }
}

double NewtonSolver::scaledResidual(const Eigen::VectorXd& r, const Eigen::VectorXd& x) {
  if (rows_ != r.size()) return std::numeric_limits<double>::infinity();
  formScales(x);
  // Rows with r_i = 0 count 0; a non-zero residual in a row without scale is +∞
  // (vectorized: the scale is floored only to keep 0/0 out of the maximum; a NaN in r
  // propagates to ρ, which the caller treats as no test).
  const auto a = r.array().abs();
  if (zeroScale_ && ((a > 0) && !(eqScale_.array() > 0)).any()) return std::numeric_limits<double>::infinity();
  return (a * inverseScale_.array()).maxCoeff<Eigen::PropagateNaN>();
}

double NewtonSolver::denseResidualError() const {
  double e = 0.0;
  if (inverseScale_.size() != r_.size()) return e;
  for (std::size_t q = 0; q < denseGain_.size(); ++q)
    e += denseGain_[q] * std::abs(r_[denseRows_[q]]) * inverseScale_[denseRows_[q]];
  return e;
}

void NewtonSolver::applyResolved(NonlinearProblem& p, Eigen::VectorXd& x, NewtonRecord& fail) {
  const int nq = p.numCoordinates();
  lost_.setZero(x.size());
  for (int i = 0; i < nq; ++i) {
    const double xn = x[i] + dx_[i];
    lost_[i] = dx_[i] - (xn - x[i]);  // exact: the part of the correction rounding dropped
    x[i] = xn;
  }
  for (int i = nq; i < x.size(); ++i) x[i] += dx_[i];
  const CscMatrix* J = p.lastJacobian();
  if (!J || J->n < nq || nq == 0) return;
  // ‖J·lost‖ ≤ ‖J‖∞‖lost‖∞: the product is formed only when that bound is not already
  // far below the residual just solved for (‖J‖∞ sampled every 64 matrices, its maximum
  // kept: an overestimate only costs a product).
  if (stats_.jacobians != normSampled_ && (normSampled_ < 0 || stats_.jacobians % 64 == 0)) {
    normSampled_ = stats_.jacobians;
    rowSums_.setZero(nq);
    for (int j = 0; j < nq; ++j)
      for (int k = J->colPtr[j]; k < J->colPtr[j + 1]; ++k)
        if (J->rowIdx[k] < nq) rowSums_[J->rowIdx[k]] += std::abs(J->values[k]);
    normJ_ = std::max(normJ_, rowSums_.maxCoeff());
  }
  const double rmax = r_.head(nq).cwiseAbs().maxCoeff();
  if (normJ_ * lost_.head(nq).cwiseAbs().maxCoeff() <= 0.5 * rmax) return;
  // r(x_new) ≈ r + J·(applied) = (r + J·Δ) − J·lost, and r + J·Δ is what the accepted
  // iteration leaves anyway: J·lost is the residual rounding adds.
  lostResidual_.setZero(x.size());
  for (int j = 0; j < nq; ++j)
    if (lost_[j] != 0.0)
      for (int k = J->colPtr[j]; k < J->colPtr[j + 1]; ++k)
        if (J->rowIdx[k] < nq) lostResidual_[J->rowIdx[k]] += J->values[k] * lost_[j];
  // Usually far below the residual just solved for: then there is nothing to check.
  // Round-off of a converged iterate is also "not far below" a residual at round-off:
  // it is nothing when far below the model's forces (the largest term of the last
  // scale evaluated, with a margin of 100 to the threshold below).
  const double lostMax = lostResidual_.head(nq).cwiseAbs().maxCoeff();
  if (lostMax <= 0.5 * rmax || lostMax <= 1e-8 * forceScale_) return;
  if (!p.residualScale(x, scale_)) return;
  forceScale_ = scale_.head(nq).maxCoeff();
  // Rows where every term is tiny (a free end's moment) sit at the rounding floor of
  // their neighbours' stiffness: what matters is lost force against the model's forces.
  const double floor = 1e-6 * forceScale_;
  int worst = -1;
  double ratio = 0;
  for (int i = 0; i < nq; ++i) {
    const double q = std::abs(lostResidual_[i]) / (scale_[i] + 1e-300);
    if (std::abs(lostResidual_[i]) > std::max(1e-6 * scale_[i], floor) && q > ratio) {
      ratio = q;
      worst = i;
    }
  }
  if (worst < 0) return;
  fail.residual = std::abs(lostResidual_[worst]);
  fail.worstIndex = worst;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "the correction is below the precision of the coordinates but leaves %.3g of the %.3g that the "
                "equation balances unresolved: a stiffness too large for double precision (a spring or penalty whose "
                "deflection rounds to zero), or an iterate far outside the model's scale",
                std::abs(lostResidual_[worst]), scale_[worst]);
  refreshNext_ = true;
  throw ConvergenceError(buf, fail);
}

// The increment norm weighs with the iterate's own magnitude (T-35), so an iterate that
// has run away (|x| ~ 1e26 after a divergent stretch, seen on the spaghetti's retrieval)
// would meet a tolerance of its own size. No step of a model moves its coordinates by
// 1e8 times the model's size (the largest coordinate at the step's start, at least 1):
// an iterate beyond that is divergence, never a solution.
void NewtonSolver::checkScale(const Eigen::VectorXd& x, const Eigen::VectorXd& x0, int nq, NewtonRecord& fail) const {
  if (nq == 0) return;
  // Vectorized maxima without the index (a NaN propagates); the index only for the message.
  const double size = std::max(1.0, x0.head(nq).cwiseAbs().maxCoeff<Eigen::PropagateNaN>());
  const double moved = (x.head(nq) - x0.head(nq)).cwiseAbs().maxCoeff<Eigen::PropagateNaN>();
  if (!(moved <= 1e8 * size)) {
    (x.head(nq) - x0.head(nq)).cwiseAbs().maxCoeff(&fail.worstIndex);
    fail.increment = moved;
    fail.residual = r_.cwiseAbs().maxCoeff();
    throw ConvergenceError("Newton ran away: the iterate moved " + std::to_string(moved) +
                               " from the step's start, a model of size " + std::to_string(size) + " (divergence)",
                           fail);
  }
}

// (T-67): a step costs at least one residual and one back substitution; what a kept
// matrix's step costs beyond that is rent paid for not buying a new matrix. Not charged:
// a step a fresh matrix would not have shortened (θ_fresh ‖Δ₁‖ beyond the residual
// test's safety) and one whose following increment a fresh matrix would not have made
// smaller (at most 2 θ_fresh ‖Δ₁‖).
void NewtonSolver::chargeKeptMatrix(long workBefore, double first, double following) {
  const long work = stats_.iterations + stats_.residuals - workBefore;
  if (fresh_ || refreshNext_ || !(opt_.matrixCost > 0) || work <= 2) return;
  const double freshFollowing = freshRate_ * first;
  if (freshFollowing > opt_.residualSafety || !(following > 2.0 * freshFollowing)) return;
  rentPaid_ += static_cast<double>(work - 2);
  if (rentPaid_ >= opt_.matrixCost) refreshNext_ = true;
}

// The residual's round-off floor in the scaled measure: a row whose terms are of the size
// S_i cannot be evaluated closer to zero than a few ε of that, and the rounding of x + Δ
// leaves a residual of the same size. S_i = Σ_j |J_ij||x_j|, once per scale.
double NewtonSolver::floorOf(const Eigen::VectorXd& terms) const {
  return 8.0 * std::numeric_limits<double>::epsilon() * (terms.array() * inverseScale_.array()).maxCoeff();
}

double NewtonSolver::roundoffFloor(const Eigen::VectorXd& x) {
  if (inverseScale_.size() != rows_ || rows_ != x.size()) return 0.0;
  if (residualFloor_ >= 0.0) return residualFloor_;
  termScale_.setZero(rows_);
  for (int j = 0; j < absJ_.n; ++j)
    for (int k = absJ_.colPtr[j]; k < absJ_.colPtr[j + 1]; ++k)
      termScale_[absJ_.rowIdx[k]] += absJ_.values[k] * std::abs(x[j]);
  residualFloor_ = floorOf(termScale_);
  return residualFloor_;
}

// |J||x| misses the terms that do not scale with the coordinates (a beam's axial force
// EA|r'| at zero displacement, a multiplier's force): where it does not explain a residual
// that stalled, the residual's own term magnitudes (System's channel residuals) are asked
// for. Only at a stall (rare).
double NewtonSolver::stalledFloor(NonlinearProblem& p, const Eigen::VectorXd& x) {
  const double floor = roundoffFloor(x);
  if (inverseScale_.size() != rows_ || !p.residualScale(x, scale_) || scale_.size() != rows_) return floor;
  return std::max(floor, floorOf(scale_));
}

// The audit: the accepted iterate continued with full Newton (a new matrix per iteration,
// on its own factorization, so that the kept one is untouched) to the step's solution.
// Four iterations from within a few tolerances reach round-off.
void NewtonSolver::auditAccepted(NonlinearProblem& p, const Eigen::VectorXd& x) {
  if (!auditSolver_) auditSolver_ = makeLinearSolver(LinearSolverKind::Klu);
  auditX_ = x;
  for (int k = 0; k < 4; ++k) {
    p.residual(auditX_, auditR_);
    const CscMatrix& J = p.jacobian(auditX_);
    auditSolver_->analyze(J);
    auditSolver_->factorize(J);
    auditD_ = -auditR_;
    auditSolver_->solve(auditD_.data());
    auditX_ += auditD_;
  }
  const double d = norm(Eigen::VectorXd(auditX_ - x), x, p.numCoordinates());
  ++stats_.audited;
  if (!(d <= 1.0)) ++stats_.auditBeyond;
  stats_.auditMax = std::max(stats_.auditMax, d);
  if (debug) std::fprintf(stderr, "  audit: accepted iterate %.3g tolerances from the solution\n", d);
}

void NewtonSolver::solve(NonlinearProblem& p, Eigen::VectorXd& x) {
  const int nq = p.numCoordinates();
  const long work0 = stats_.iterations + stats_.residuals;
  double firstIncrement = 0.0, secondIncrement = 0.0;  // of the first attempt (T-67)
  NewtonRecord fail;
  std::string reason;
  if (!opt_.modified || !haveMatrix_ || refreshNext_)
    refresh(p, x);
  else
    fresh_ = false;
  x0_ = x;
  const Eigen::VectorXd& x0 = x0_;
  // A stale matrix gets one retry from the start point with a fresh one.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (attempt == 1) {
      if (fresh_) break;
      x = x0;
      refresh(p, x);
    }
    double prev = 0;
    int rated = 0;  // contraction rates measured with the current fresh matrix
    double eta = (attempt == 0 && opt_.trustPreviousRate) ? std::pow(std::max(eta_, 1e-8), 0.8) : 1.0;
    // γ of earlier solves, decaying: a calibration that is not renewed loosens slowly.
    double gammaStep = attempt == 0 ? 0.5 * gamma_ : 0.0;
    bool restart = false;
    // The border is renewed at most once per attempt: at its first iterate when the last
    // step asked for it, or at a stale matrix's stall.
    bool renewPending = attempt == 0 && borderNext_ && !fresh_, renewed = false;
    borderNext_ = false;
    // A kept matrix whose border has not been renewed in this attempt, with a border to renew.
    auto borderRenewable = [&] { return !fresh_ && !renewed && !linear_->borderUnknowns().empty(); };
    // The end of a converged solve: x accepted, the rates carried to the next one, the
    // kept matrix charged with what this solve cost (T-67), given the increment that
    // followed the first (measured, or the residual test's estimate of it).
    auto accept = [&](double following) {
      checkScale(x, x0, nq, fail);
      eta_ = eta;
      gamma_ = gammaStep;
      chargeKeptMatrix(work0, firstIncrement, following);
      if (audit_) auditAccepted(p, x);
    };
    bool residualTestable = false;  // the residual test could judge the last iterate
    bool incrementPassed = false;   // the increment test passed the current iterate
    double rhoPrev = 0.0;           // ρ of the iterate before
    for (int it = 1; it <= opt_.maxIterations && !restart; ++it) {
      p.residual(x, r_);
      ++stats_.residuals;
      fail.iterations = it;
      // Residual test (T-57a): x is accepted as it is, without solving for its increment,
      // when the error it still carries, estimated from its scaled residual, is within
      // residualSafety tolerances.
      const double rho = opt_.residualTest ? scaledResidual(r_, x) : 0.0;
      const double gammaTest = std::max(gammaStep, gammaMatrix_);
      // The error left is J⁻¹r: γρ + Σ g_i ρ_i over the dense rows bounds the kept matrix's
      // J_k⁻¹r, and J⁻¹ = (I − M)⁻¹J_k⁻¹ with the iteration's contraction M adds the factor
      // 1/(1 − θ) = 1 + η.
      const double estimate =
          std::max(gammaStep * rho, gammaMatrix_ * rho + denseResidualError()) * (1.0 + std::min(eta, 1.0));
      residualTestable = opt_.residualTest && std::isfinite(rho) && gammaTest > 0;
      if (debug && it > 1)
        std::fprintf(stderr, "  residual test: rho %.3e gamma %.3g (step %.3g, matrix %.3g) estimate %.3e\n", rho,
                     gammaTest, gammaStep, gammaMatrix_, estimate);
      if (opt_.residualTest && it > 1 && (rho == 0.0 || (residualTestable && estimate <= opt_.residualSafety))) {
        accept(it == 2 ? gammaTest * rho : secondIncrement);
        return;
      }
      // A residual within ten times its round-off floor (or one that the last correction did
      // not halve, within ten times the floor of its own terms) cannot certify the iterate:
      // with an ill-conditioned matrix (γ_J ≈ 7e5 on the spaghetti at 102 000 elements), a
      // fine mesh or a tolerance near the precision of the coordinates, γ times the floor
      // lies above the residual test's threshold. The increment test, which passed, judges.
      if (incrementPassed &&
          (rho <= 10.0 * roundoffFloor(x) || (!(rho < 0.5 * rhoPrev) && rho <= 10.0 * stalledFloor(p, x)))) {
        accept(secondIncrement);
        return;
      }
      rhoPrev = rho;
      incrementPassed = false;
      if (!opt_.modified && it > 1) refresh(p, x);
      if (renewPending) {
        renewPending = false;
        renewed = true;
        if (debug) std::fprintf(stderr, "  border renewed\n");
        if (!renewBorder(p, x)) refresh(p, x);
      }
      dx_ = -r_;
      linear_->solve(dx_.data());
      ++stats_.iterations;
      const double n = norm(dx_, x, nq);
      if (opt_.residualTest && rho > 0 && std::isfinite(rho) && std::isfinite(n))
        gammaStep = std::max(gammaStep, n / rho);
      if (debug) {
        int worst = 0;
        double wv = 0;
        for (int i = 0; i < nq; ++i) {
          const double v = std::abs(dx_[i]) / toleratedError(opt_, x[i]);
          if (v > wv) {
            wv = v;
            worst = i;
          }
        }
        std::fprintf(stderr, "  it %d |dx| %.3e |r| %.3e worst unknown %d\n", it, n, r_.cwiseAbs().maxCoeff(), worst);
      }
      if (!std::isfinite(n)) {  // NaN or Inf in the residual propagates to the increment
        fail.increment = n;
        fail.residual = std::numeric_limits<double>::infinity();
        fail.worstIndex = -1;
        for (int i = 0; i < r_.size(); ++i)
          if (!std::isfinite(r_[i])) {
            fail.worstIndex = i;
            break;
          }
        throw ConvergenceError(
            fail.worstIndex >= 0 ? "the residual is not finite (NaN or Inf)" : "the Newton increment is not finite",
            fail);
      }
      fail.increment = n;
      if (attempt == 0 && it == 1) firstIncrement = n;
      if (attempt == 0 && it == 2) secondIncrement = n;
      if (prev > 0) {  // prev = 0: first increment with this matrix
        const double theta = n / prev;
        // A stale matrix that stops contracting is refreshed. With a fresh matrix Newton
        // may be non-monotone far from the solution: only late growth counts as divergence.
        if (theta >= 1.0 && (!fresh_ || it > 8)) {
          reason = "Newton diverges (contraction rate " + std::to_string(theta) + ")";
          fail.residual = r_.cwiseAbs().maxCoeff(&fail.worstIndex);
          restart = true;
          continue;
        }
        eta = theta < 1.0 ? theta / (1.0 - theta) : 1e6;
        // Slower than refreshRate and than twice the slowest rate of the last fresh matrix
        // in its first solve: a new matrix for the next step, (T-66). The border first where
        // the solver has one (the free boundaries' columns change fastest, T-65), the whole
        // matrix when a renewed border has not helped enough. A fresh matrix is never
        // replaced for being slow: where the step itself is that nonlinear, a new one
        // would be too.
        if (fresh_) freshRate_ = rated++ == 0 ? theta : std::max(freshRate_, theta);
        if (!fresh_ && theta > std::max(opt_.refreshRate, 2.0 * freshRate_)) {
          if (borderRenewable())
            borderNext_ = true;
          else
            refreshNext_ = true;
        }
        // A matrix that contracts slowly is refreshed at the current iterate (from here
        // the iteration converges quadratically): a stale one at once, a fresh one from
        // the third iteration on (the matrix of the start point of a strongly nonlinear
        // step; e.g. the moving-load bridge at v > 38 m/s crawled at θ ≈ 0.46 to the
        // iteration limit).
        if (opt_.modified && theta > 0.2 && borderRenewable()) {
          x += dx_;
          renewPending = true;
          prev = 0;
          rated = 0;
          eta = 1.0;
          continue;
        }
        if (opt_.modified && theta > 0.2 && (!fresh_ || it >= 3)) {
          x += dx_;
          refresh(p, x);
          prev = 0;
          rated = 0;
          eta = 1.0;
          continue;
        }
      }
      // Accept when the estimated remaining error is within tolerance, or when the
      // increment itself is far below it (round-off level).
      incrementPassed = eta * n <= 1.0;
      if ((incrementPassed && !residualTestable) || n <= 1e-3) {
        applyResolved(p, x, fail);
        accept(secondIncrement);
        return;
      }
      applyResolved(p, x, fail);  // an iterate the residual test may accept
      prev = n;
    }
    if (!restart) {
      reason = "Newton did not converge in " + std::to_string(opt_.maxIterations) + " iterations";
      fail.residual = r_.cwiseAbs().maxCoeff(&fail.worstIndex);
    }
    if (debug) std::fprintf(stderr, "newton attempt %d failed: %s\n", attempt, reason.c_str());
  }
  refreshNext_ = true;
  throw ConvergenceError(reason, fail);
}

}  // namespace slidebeam
