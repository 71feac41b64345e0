#include "output/energy_account.h"

#include <utility>

#include "core/system.h"

namespace slidebeam {

void EnergyAccount::snapshot(const System& sys, const State& s, Snapshot& sn) const {
  sn.z = s.z;
  sys.channelResiduals(s.eval(), sn.r);
  sn.rTotal = sn.r[0] + sn.r[1] + sn.r[2] + sn.r[3];
}

void EnergyAccount::start(const System& sys, const State& s) {
  snapshot(sys, s, prev_);
  const ElementEnergy en = sys.energy(s.eval());
  kinetic_ = en.kinetic;
  strain_ = en.strain;
  e0_ = kinetic_ + strain_;
  for (double& w : work_) w = 0;
  transfer_ = 0;
  started_ = true;
}

void EnergyAccount::event(const System& sys, const State& s, double dE) {
  snapshot(sys, s, prev_);
  const ElementEnergy en = sys.energy(s.eval());
  kinetic_ = en.kinetic;
  strain_ = en.strain;
  transfer_ += dE;
}

void EnergyAccount::update(const System& sys, const State& s, bool energies) {
  snapshot(sys, s, cur_);
  const Snapshot& cur = cur_;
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
  if (energies) {
    const ElementEnergy en = sys.energy(s.eval());
    kinetic_ = en.kinetic;
    strain_ = en.strain;
  }
  std::swap(prev_, cur_);
}

double EnergyAccount::balance() const {
  return kinetic_ + strain_ - e0_ - (work_[1] + work_[2] + work_[3]) - transfer_;
}

}  // namespace slidebeam
