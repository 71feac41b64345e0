#include "constraints/joint.h"

#include <cmath>
#include <sstream>

#include "constraints/constraint_row.h"
#include "core/errors.h"

namespace slidebeam {

struct Joint::Row {
  const Joint& j;
  int row;
  template <class S>
  void operator()(const S* x, double t, S& C, S* dC) const {
    using std::cos;
    using std::sin;
    S p1x, p1y, a1, p2x, p2y, a2, d1[10], d2[10], da1[5], da2[5];
    kernels::markerPose(j.m1_, x, t, p1x, p1y, a1, d1, da1);
    kernels::markerPose(j.m2_, x + 5, t, p2x, p2y, a2, d2, da2);
    for (int i = 0; i < N - 1; ++i) dC[i] = 0.0 * x[0];
    const bool rotational = (j.type_ == Type::Rigid && row == 2) || (j.type_ == Type::Prismatic && row == 1);
    if (rotational) {
      C = a1 - a2 - j.a0_;
      for (int i = 0; i < 5; ++i) {
        dC[i] = da1[i];
        dC[5 + i] = -da2[i];
      }
      return;
    }
    if (j.type_ == Type::Prismatic) {  // n1·(p2 − p1)
      const S nx = -sin(a1), ny = cos(a1), dx = p2x - p1x, dy = p2y - p1y;
      C = nx * dx + ny * dy;
      for (int i = 0; i < 5; ++i) {
        dC[i] = -nx * d1[i] - ny * d1[5 + i] + (-cos(a1) * dx - sin(a1) * dy) * da1[i];
        dC[5 + i] = nx * d2[i] + ny * d2[5 + i];
      }
      return;
    }
    const int c = row;  // revolute / rigid position rows: x (0) or y (1)
    C = c == 0 ? S(p1x - p2x) : S(p1y - p2y);
    for (int i = 0; i < 5; ++i) {
      dC[i] = d1[5 * c + i];
      dC[5 + i] = -d2[5 * c + i];
    }
  }
};

Joint::Joint(std::string name, Type type, MarkerSpec m1, MarkerSpec m2, double angleOffset, DofMap& dofs)
    : Component(std::move(name)), type_(type), m1_(std::move(m1)), m2_(std::move(m2)), a0_(angleOffset) {
  if (m1_.onGround() && m2_.onGround()) throw InputError("joint '" + this->name() + "': both markers are on ground");
  mult0_ = dofs.addMultipliers(rows(), this);
}

void Joint::bind(const DofMap& dofs, SparseAssembler& pattern) {
  m1_.resolve(dofs);
  m2_.resolve(dofs);
  idx_.clear();
  blocks_.clear();
  for (int r = 0; r < rows(); ++r) {
    std::array<int, N> ix;
    for (int i = 0; i < 5; ++i) {
      ix[i] = m1_.idx[i];
      ix[5 + i] = m2_.idx[i];
    }
    ix[N - 1] = dofs.multIndex(mult0_ + r);
    idx_.push_back(ix);
    blocks_.push_back(pattern.addBlock(ix));
  }
}

void Joint::addResidual(const Eval& e, double* r) const {
  for (int k = 0; k < rows(); ++k) rowResidual<N>(Row{*this, k}, idx_[k].data(), e, r);
}

void Joint::addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const {
  for (int k = 0; k < rows(); ++k) rowJacobian<N>(Row{*this, k}, idx_[k].data(), e, c, blocks_[k], J);
}

double Joint::violation(int i, const Eval& e) const {
  double x[N], C, dC[N - 1];
  for (int k = 0; k < N; ++k) x[k] = idx_[i][k] >= 0 ? e.z[idx_[i][k]] : 0.0;
  Row{*this, i}(x, e.t, C, dC);
  return C;
}

void Joint::checkInitial(const Eval& e) const {
  for (int i = 0; i < rows(); ++i) {
    const double v = violation(i, e);
    if (std::abs(v) > 1e-9) {
      std::ostringstream os;
      os << "joint '" << name() << "' (" << m1_.label << " to " << m2_.label
         << ") is not satisfied at the start: " << multiplierLabel(i) << " is off by " << v
         << "; place the markers (or set angleOffset) consistently";
      throw InputError(os.str());
    }
  }
}

std::string Joint::rowName(int i) const {
  if (type_ == Type::Prismatic) return i == 0 ? "normal" : "rotation";
  return i == 0 ? "x" : i == 1 ? "y" : "rotation";
}

std::string Joint::multiplierLabel(int i) const { return "joint '" + name() + "' " + rowName(i) + " multiplier"; }

std::vector<std::string> Joint::reactionFields() const {
  std::vector<std::string> f;
  for (int i = 0; i < rows(); ++i) f.push_back("lambda_" + rowName(i));
  return f;
}

double Joint::reaction(int id, const Eval& e, const double*) const { return lambda(id, e); }

}  // namespace slidebeam
