// Tags provided by core: <output> and the energy sensor.
#include "core/energy_sensor.h"
#include "core/scene/loader.h"

namespace slidebeam {

void registerCoreTags(TagRegistry& r) {
  r.add("output", [](const Tag& t, SceneBuilder& b) {
    OutputOptions& o = b.scene().output;
    o.sensorEvery = t.number("sensorEvery", 0.0);
    if (o.sensorEvery < 0) t.fail("sensorEvery", "must not be negative");
    if (t.has("vtkEvery")) {
      o.vtkEvery = t.number("vtkEvery");
      if (o.vtkEvery < 0) t.fail("vtkEvery", "must not be negative");
    }
    o.vtk = t.flag("vtk", true);
    t.noChildren();
  });
  r.addSensor("energy", [](const Tag& t, SceneBuilder& b) {
    t.flag("energy", true);
    b.scene().sensors.push_back(std::make_unique<EnergySensor>(t.id()));
  });
}

}  // namespace slidebeam
