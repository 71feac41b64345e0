#include "output/energy_account.h"

#include "core/system.h"

namespace slidebeam {

EnergyAccount::Snapshot EnergyAccount::snapshot(const System& sys, const State& s) const {
  Snapshot sn;
  sn.z = s.z;
  sys.channelResiduals(s.eval(), sn.r);
  sn.rTotal = sn.r[0] + sn.r[1] + sn.r[2] + sn.r[3];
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
  auto channel = [](WorkChannel c) { return static_cast<int>(c); };
  const int L = channel(WorkChannel::Load), G = channel(WorkChannel::Guide), S = channel(WorkChannel::Support);
  work_[L] += coordWork(prev_.r[L], cur.r[L]);
  work_[G] += coordWork(prev_.r[G], cur.r[G]);
  double ws = coordWork(prev_.r[S], cur.r[S]);
  for (const auto& dr : d.driven())
    ws += 0.5 * (prev_.rTotal[dr.index] + cur.rTotal[dr.index]) * (cur.z[dr.index] - prev_.z[dr.index]);
  work_[S] += ws;
  const ElementEnergy en = sys.energy(s.eval());
  kinetic_ = en.kinetic;
  strain_ = en.strain;
  prev_ = std::move(cur);
}

double EnergyAccount::balance() const { return kinetic_ + strain_ - e0_ - (work_[1] + work_[2] + work_[3]); }

}  // namespace slidebeam
