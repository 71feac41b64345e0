#include "core/marker.h"

#include "core/errors.h"

namespace slidebeam {

MarkerSpec MarkerSpec::ground(double x, double y, double angle) {
  MarkerSpec m;
  m.lx = x;
  m.ly = y;
  m.la = angle;
  m.label = "ground";
  return m;
}

MarkerSpec MarkerSpec::on(const Attachment& host, double lx, double ly, double la) {
  MarkerSpec m;
  m.host = host;
  m.lx = lx;
  m.ly = ly;
  m.la = la;
  m.label = host.label;
  return m;
}

bool MarkerSpec::onGround() const {
  for (CoordId c : host.coords)
    if (c >= 0) return false;
  return true;
}

void MarkerSpec::resolve(const DofMap& dofs) {
  for (int i = 0; i < 5; ++i) idx[i] = host.coords[i] >= 0 ? dofs.index(host.coords[i]) : -1;
  for (int i = 0; i < 5; ++i)
    if (host.mustBeDriven[i] && host.coords[i] >= 0 && !dofs.isDriven(host.coords[i]))
      throw InputError(label + ": " + host.requirement);
}

}  // namespace slidebeam
