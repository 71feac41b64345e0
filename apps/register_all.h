#pragma once
#include "core/scene/loader.h"

namespace slidebeam {
/// The registry of every scene tag slidebeam knows.
const TagRegistry& allTags();
}  // namespace slidebeam
