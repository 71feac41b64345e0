#include "tests/support/scene_fixture.h"

#include "core/errors.h"
#include "scene/standard_tags.h"

namespace slidebeam::test {

Scene sceneFromText(const std::string& xml, const Overrides& o) { return loadSceneText(xml, "test.xml", o, allTags()); }

std::string sceneError(const std::string& xml, const Overrides& o) {
  try {
    sceneFromText(xml, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace slidebeam::test
