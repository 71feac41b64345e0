#include "solvers/static_solver.h"

#include <sstream>

#include "core/errors.h"

namespace slidebeam {

class StaticSolver::Problem final : public NonlinearProblem {
 public:
  Problem(System& sys, State& s, double factor) : sys_(sys), s_(s) {
    s_.loadFactor = factor;
    sys_.applyDriven(s_);  // controlled prescriptions follow the factor (theory §T-13.1)
    s_.zd.setZero();
    s_.zdd.setZero();
  }
  int size() const override { return sys_.nUnknowns(); }
  int numCoordinates() const override { return sys_.dofs().nFree(); }
  void residual(const Eigen::VectorXd& x, Eigen::VectorXd& r) override {
    s_.z.head(size()) = x;
    sys_.residual(s_.eval(), full_);
    r = full_.head(size());
  }
  bool residualScale(const Eigen::VectorXd& x, Eigen::VectorXd& scale) override {
    s_.z.head(size()) = x;
    sys_.residualScale(s_.eval(), full_);
    scale = full_.head(size());
    return true;
  }
  // The system's matrix: its coordinate block is the iteration matrix's (the multiplier
  // rows and columns differ only by scaling), and it outlives this problem.
  const CscMatrix* lastJacobian() const override { return &sys_.matrix(); }
  const CscMatrix& jacobian(const Eigen::VectorXd& x) override {
    s_.z.head(size()) = x;
    sys_.jacobian(s_.eval(), {1.0, 0.0, 0.0});
    return sys_.matrix();
  }

 private:
  System& sys_;
  State& s_;
  Eigen::VectorXd full_;
};

StaticSolver::StaticSolver(System& sys, StaticOptions opt) : sys_(sys), opt_(opt), newton_(opt.newton, opt.linear) {
  require(opt.loadSteps >= 1, "StaticSolver: loadSteps must be >= 1");
}

const StaticStats& StaticSolver::stats() const {
  stats_.newton = newton_.stats();
  return stats_;
}

bool StaticSolver::solve(State& s, const std::function<void(const State&, double)>& loadStep,
                         const std::atomic<bool>* stop) {
  sys_.applyDriven(s);
  // Statics is at rest; initial rates given by the scene are kept for a following
  // dynamic analysis (e.g. a model moving as a whole).
  const Eigen::VectorXd rates = s.zd;
  s.zd.setZero();
  s.zdd.setZero();
  double done = 0.0, inc = 1.0 / opt_.loadSteps;
  int bisections = 0;
  while (done < 1.0 - 1e-12) {
    const double target = std::min(1.0, done + inc);
    const Eigen::VectorXd saved = s.z;
    Problem p(sys_, s, target);
    Eigen::VectorXd x = s.z.head(sys_.nUnknowns());
    std::string why;  // empty: converged
    NewtonRecord rec;
    try {
      newton_.solve(p, x);
    } catch (const ConvergenceError& e) {
      why = e.why();
      rec = e.record();
    } catch (const SingularMatrixError& e) {
      s.z = saved;  // never leave a diverged iterate behind (it would be drawn)
      s.loadFactor = done;
      std::ostringstream os;
      os << "statics: singular stiffness matrix at load factor " << target;
      if (e.column() >= 0) os << "; unconstrained: " << sys_.dofs().label(e.column());
      throw NumericalError(os.str(), s.t);
    }
    bool ok = why.empty();
    if (ok) {
      s.z.head(sys_.nUnknowns()) = x;
      ok = s.z.allFinite();
      if (ok) sys_.checkState(s.eval());
    }
    if (!ok) {
      s.z = saved;
      s.loadFactor = done;
      if (bisections >= opt_.maxBisections) {
        std::ostringstream os;
        os << "statics: " << (why.empty() ? "non-finite state" : why) << " at load factor " << target << " after "
           << bisections << " bisections; max |residual| = " << rec.residual;
        if (rec.worstIndex >= 0) os << " at " << sys_.dofs().label(rec.worstIndex);
        throw NumericalError(os.str(), s.t);
      }
      inc *= 0.5;
      ++bisections;
      ++stats_.bisections;
      continue;
    }
    done = target;
    ++stats_.loadSteps;
    if (loadStep) loadStep(s, done);
    if (stop && stop->load() && done < 1.0 - 1e-12) {
      s.zd = rates;
      return false;
    }
  }
  s.zd = rates;
  sys_.applyDriven(s);
  return true;
}

}  // namespace slidebeam
