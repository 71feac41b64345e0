#include "core/energy_account.h"

#include "core/system.h"

namespace slidebeam {

EnergyAccount::Snapshot EnergyAccount::snapshot(const System& sys, const State& s) const {
  Snapshot sn;
  sn.z = s.z;
  const Eval e = s.eval();
  sys.channelResidual(e, WorkChannel::Load, sn.rLoad);
  sys.channelResidual(e, WorkChannel::Support, sn.rSupport);
  sys.channelResidual(e, WorkChannel::Guide, sn.rGuide);
  sys.residual(e, sn.rTotal);
  return sn;
}

void EnergyAccount::start(const System& sys, const State& s) {
  prev_ = snapshot(sys, s);
  const ElementEnergy en = sys.energy(s.eval());
  kinetic_ = en.kinetic;
  strain_ = en.strain;
  e0_ = kinetic_ + strain_;
  for (double& w : work_) w = 0;
  started_ = true;
}

void EnergyAccount::update(const System& sys, const State& s) {
  Snapshot cur = snapshot(sys, s);
  const DofMap& d = sys.dofs();
  // Coordinate increments over all coordinate rows (free and driven; not multipliers).
  auto coordWork = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    double w = 0;
    for (int i = 0; i < d.size(); ++i) {
      if (d.isMultiplierIndex(i)) continue;
      w -= 0.5 * (a[i] + b[i]) * (cur.z[i] - prev_.z[i]);
    }
    return w;
  };
  work_[static_cast<int>(WorkChannel::Load)] += coordWork(prev_.rLoad, cur.rLoad);
  work_[static_cast<int>(WorkChannel::Guide)] += coordWork(prev_.rGuide, cur.rGuide);
  double ws = coordWork(prev_.rSupport, cur.rSupport);
  for (const auto& dr : d.driven())
    ws += 0.5 * (prev_.rTotal[dr.index] + cur.rTotal[dr.index]) * (cur.z[dr.index] - prev_.z[dr.index]);
  work_[static_cast<int>(WorkChannel::Support)] += ws;
  const ElementEnergy en = sys.energy(s.eval());
  kinetic_ = en.kinetic;
  strain_ = en.strain;
  prev_ = std::move(cur);
}

double EnergyAccount::balance() const {
  return kinetic_ + strain_ - e0_ - (work_[1] + work_[2] + work_[3]);
}

}  // namespace slidebeam
