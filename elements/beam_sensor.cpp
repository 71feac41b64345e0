#include "elements/beam_sensor.h"

#include <cmath>
#include <limits>

#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"

namespace slidebeam {

BeamSensor::BeamSensor(std::string name, const Beam2D& beam, Where where, double value, std::vector<std::string> fields)
    : Sensor(std::move(name)), beam_(beam), where_(where), value_(value), fields_(std::move(fields)) {}

std::vector<std::string> BeamSensor::validFields(Where w) {
  if (w == Where::Domain) return {"length", "elements"};
  return {"u1", "u2", "theta", "X", "x", "y"};
}

double BeamSensor::locate(const Eval& e) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  switch (where_) {
    case Where::Xi: return value_;
    case Where::Boundary: return static_cast<const SlidingBeam2D&>(beam_).boundaryXi(static_cast<int>(value_));
    case Where::Axial:
    case Where::Material: {
      // s(ξ) = X(ξ) + u1(ξ) − x (axial) or X(ξ) − X0 (material) is linear in each element.
      auto s = [&](int n) {
        const double xi = beam_.node(n).xi;
        double v = beam_.materialCoordinate(xi, e) - value_;
        if (where_ == Where::Axial) v += e.z[beam_.index(n, 0)];
        return v;
      };
      double sa = s(0);
      for (int el = 0; el < beam_.numElements(); ++el) {
        const auto& E = beam_.element(el);
        const double sb = s(E.b);
        if ((sa <= 0 && sb >= 0) || (sa >= 0 && sb <= 0)) {
          const double w = sa == sb ? 0.0 : sa / (sa - sb);
          return beam_.node(E.a).xi + w * E.h;
        }
        sa = sb;
      }
      return nan;
    }
    case Where::Domain: return nan;
  }
  return nan;
}

void BeamSensor::evaluate(const SensorContext& c, std::vector<double>& out) const {
  const Eval e = c.state.eval();
  if (where_ == Where::Domain) {
    // An empty domain (§T-14.4) has length 0 and no elements: both are numbers.
    const auto& sb = static_cast<const SlidingBeam2D&>(beam_);
    const int d = static_cast<int>(value_);
    for (const std::string& f : fields_)
      out.push_back(f == "length" ? sb.domainLength(d, e) : sb.domain(d).numElements);
    return;
  }
  const double xi = locate(e);
  if (!std::isfinite(xi)) {
    out.insert(out.end(), fields_.size(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  Beam2D::Field f = beam_.field(xi, e);
  if (frame_) {  // position relative to the body, in its axes
    const double bx = e.z[frame_->index(0)], by = e.z[frame_->index(1)], ph = e.z[frame_->index(2)];
    const double dx = f.x - bx, dy = f.y - by, cp = std::cos(ph), sp = std::sin(ph);
    f.x = cp * dx + sp * dy;
    f.y = -sp * dx + cp * dy;
  }
  double X = f.X;
  if (where_ == Where::Boundary)
    X = e.z[static_cast<const SlidingBeam2D&>(beam_).boundaryIndex(static_cast<int>(value_))];
  for (const auto& n : fields_) {
    if (n == "u1")
      out.push_back(f.u1);
    else if (n == "u2")
      out.push_back(f.u2);
    else if (n == "theta")
      out.push_back(f.theta);
    else if (n == "X")
      out.push_back(X);
    else if (n == "x")
      out.push_back(f.x);
    else if (n == "y")
      out.push_back(f.y);
  }
}

}  // namespace slidebeam
