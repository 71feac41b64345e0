// The tag families of the scene format, one file each (scene/<family>_tags.cpp). A new
// element, constraint or load adds its tags with one registration line in its own file
// or in a registry of its own (see tests/unit/test_extension.cpp).
#pragma once
#include "scene/loader.h"

namespace slidebeam {

void registerOutputTags(TagRegistry& r);     ///< <output>, energy sensor
void registerBeamTags(TagRegistry& r);       ///< <beam>, <slidingBeam>, <initial>
void registerBodyTags(TagRegistry& r);       ///< <rigidBody>, <pointMass>
void registerLoadTags(TagRegistry& r);       ///< <distributedLoad>, <pointLoad>, <gravity>, <bodyLoad>
void registerPrescribeTags(TagRegistry& r);  ///< <fix>, <prescribe>, <boundary>
void registerSupportTags(TagRegistry& r);    ///< <section>, <movingSupport>, <prismaticGuide>
void registerMarkerTags(TagRegistry& r);     ///< <joint>, <springDamper>
void registerSensorTags(TagRegistry& r);     ///< <sensor beam|body|momentum|constraint>
void registerAnalysisTags(TagRegistry& r);   ///< <static>, <dynamic>

}  // namespace slidebeam
