// Energy sensor: kinetic and strain energy, the work of loads, supports and guides,
// the energy change of topology events (transfer, docs/theory.md §T-14.5), and the
// balance (T + W_int)(t) − (T + W_int)(0) − ΣW − transfer, zero for an exact balance [J].
#pragma once
#include "output/energy_account.h"
#include "output/sensor.h"

namespace slidebeam {

class EnergySensor final : public Sensor {
 public:
  using Sensor::Sensor;
  std::vector<std::string> components() const override {
    return {"kinetic", "strain", "work_load", "work_support", "work_guide", "transfer", "balance"};
  }
  void evaluate(const SensorContext& c, std::vector<double>& out) const override {
    const EnergyAccount& e = *c.energy;
    out.insert(out.end(), {e.kinetic(), e.strain(), e.work(WorkChannel::Load), e.work(WorkChannel::Support),
                           e.work(WorkChannel::Guide), e.transfer(), e.balance()});
  }
  bool needsEnergy() const override { return true; }
};

}  // namespace slidebeam
