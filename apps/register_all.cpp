#include "apps/register_all.h"

#include "constraints/scene_tags.h"
#include "elements/scene_tags.h"
#include "solvers/analysis.h"

namespace slidebeam {

const TagRegistry& allTags() {
  static const TagRegistry r = [] {
    TagRegistry x;
    registerCoreTags(x);
    registerElementTags(x);
    registerConstraintTags(x);
    registerSolverTags(x);
    return x;
  }();
  return r;
}

}  // namespace slidebeam
