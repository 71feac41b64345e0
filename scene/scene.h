// A loaded scene: the Model it describes, with the file it came from and its parameters.
#pragma once
#include <string>

#include "core/expression.h"
#include "model/model.h"

namespace slidebeam {

struct Scene {
  std::string file;  ///< path of the scene file
  std::string name;  ///< <scene name=...>
  std::string stem;  ///< file name without directory and extension
  ParameterSet params;
  int outputTagLine = 0;  ///< line of <output>, 0 if none (there may be one)
  Model model;
};

}  // namespace slidebeam
