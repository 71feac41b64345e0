#include "elements/body_sensor.h"

#include "core/system.h"

namespace slidebeam {

void BodySensor::evaluate(const SensorContext& c, std::vector<double>& out) const {
  const State& s = c.state;
  for (const auto& f : fields_) {
    if (f == "x")
      out.push_back(s.z[body_.index(0)]);
    else if (f == "y")
      out.push_back(s.z[body_.index(1)]);
    else if (f == "phi")
      out.push_back(s.z[body_.index(2)]);
    else if (f == "vx")
      out.push_back(s.zd[body_.index(0)]);
    else if (f == "vy")
      out.push_back(s.zd[body_.index(1)]);
    else
      out.push_back(s.zd[body_.index(2)]);
  }
}

void MomentumSensor::evaluate(const SensorContext& c, std::vector<double>& out) const {
  const Momentum m = c.sys.momentum(c.state.eval());
  out.insert(out.end(), {m.px, m.py, m.L});
}

}  // namespace slidebeam
