#include "scene/standard_tags.h"

#include "scene/tag_families.h"

namespace slidebeam {

TagRegistry standardTags() {
  TagRegistry r;
  registerOutputTags(r);
  registerBeamTags(r);
  registerBodyTags(r);
  registerLoadTags(r);
  registerPrescribeTags(r);
  registerSupportTags(r);
  registerMarkerTags(r);
  registerSensorTags(r);
  registerAnalysisTags(r);
  return r;
}

const TagRegistry& allTags() {
  static const TagRegistry r = standardTags();
  return r;
}

}  // namespace slidebeam
