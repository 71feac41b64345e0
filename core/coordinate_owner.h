// What owns coordinates and multipliers in a DofMap: anything that can name them in
// messages. Component is one; the DofMap needs nothing else of its owners.
#pragma once
#include <string>

namespace slidebeam {

class CoordinateOwner {
 public:
  virtual ~CoordinateOwner() = default;
  /// Describes local coordinate number `i` for messages ("slidingBeam 'b' node 3 u2").
  virtual std::string coordinateLabel(int i) const = 0;
  /// Describes local multiplier number `i` for messages.
  virtual std::string multiplierLabel(int i) const = 0;
};

}  // namespace slidebeam
