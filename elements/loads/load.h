// Base of applied loads: a magnitude scaled by an optional time function and by the
// static load factor. Loads are in the Load work channel of the energy balance.
#pragma once
#include "core/component.h"
#include "core/time_function.h"

namespace slidebeam {

class Load : public Component {
 public:
  Load(std::string name, TimeFunctionPtr scale) : Component(std::move(name)), scale_(std::move(scale)) {}
  WorkChannel workChannel() const override { return WorkChannel::Load; }

 protected:
  /// Current factor: scale(t) · loadFactor.
  double factor(const Eval& e) const { return (scale_ ? scale_->value(e.t) : 1.0) * e.loadFactor; }

 private:
  TimeFunctionPtr scale_;
};

}  // namespace slidebeam
