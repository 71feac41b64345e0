// Building systems from scene text in unit tests.
#pragma once
#include <string>

#include "scene/loader.h"

namespace slidebeam::test {

/// Loads scene XML text with all tags (file name "test.xml" in messages).
Scene sceneFromText(const std::string& xml, const Overrides& o = {});
/// The InputError message a scene text produces, or "" if it loads.
std::string sceneError(const std::string& xml, const Overrides& o = {});

}  // namespace slidebeam::test
