#pragma once
#include "core/scene/loader.h"

namespace slidebeam {
/// Registers fix, prescribe, boundary, section, movingSupport, prismaticGuide and the
/// constraint sensor kind.
void registerConstraintTags(TagRegistry& r);
}  // namespace slidebeam
