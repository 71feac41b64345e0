// The registry of the scene format: every tag family slidebeam ships.
#pragma once
#include "scene/loader.h"

namespace slidebeam {

/// Every scene tag slidebeam knows (built once).
const TagRegistry& allTags();
/// A fresh copy of it, for programs that add tags of their own:
///   TagRegistry r = standardTags();  r.add("groundSpring", groundSpringTag);
TagRegistry standardTags();

}  // namespace slidebeam
