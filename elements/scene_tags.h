#pragma once
#include "core/scene/loader.h"

namespace slidebeam {
/// Registers beam, slidingBeam, pointMass, initial, distributedLoad, pointLoad, gravity
/// and the beam sensor kind.
void registerElementTags(TagRegistry& r);
}  // namespace slidebeam
