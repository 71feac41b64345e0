// Output tags: <output> (sampling of sensors.csv and the series) and the energy sensor.
#include "output/energy_sensor.h"
#include "scene/loader.h"

namespace slidebeam {

void registerOutputTags(TagRegistry& r) {
  r.add("output", [](const Tag& t, SceneBuilder& b) {
    if (b.scene().outputTagLine > 0)
      t.fail("", "a second <output> (the first is at line " + std::to_string(b.scene().outputTagLine) + ")");
    b.scene().outputTagLine = t.line();
    OutputOptions& o = b.model().output();
    o.sensorEvery = t.number("sensorEvery", 0.0);
    if (o.sensorEvery < 0) t.fail("sensorEvery", "must not be negative");
    if (t.has("vtkEvery")) {
      o.vtkEvery = t.number("vtkEvery");
      if (o.vtkEvery < 0) t.fail("vtkEvery", "must not be negative");
    }
    o.vtk = t.flag("vtk", true);
    o.filterReactions = t.choice("reactions", {"filtered", "raw"}, "filtered") == "filtered";
  });
  r.addSensor("energy", [](const Tag& t, SceneBuilder& b) {
    t.flag("energy", true);
    b.model().addSensor<EnergySensor>(t.id());
  });
}

}  // namespace slidebeam
