#include "core/component.h"

#include <limits>

namespace slidebeam {

std::vector<ReactionColumn> Component::reactionColumns(const std::vector<std::string>& fields) const {
  // Default: one column per selected field, numbered by its place in reactionFields().
  const std::vector<std::string> all = reactionFields();
  std::vector<ReactionColumn> cols;
  for (const auto& f : fields)
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i] == f) cols.push_back({f, static_cast<int>(i)});
  return cols;
}

double Component::reaction(int, const Eval&, const double*) const { return std::numeric_limits<double>::quiet_NaN(); }

}  // namespace slidebeam
