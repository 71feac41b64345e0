// The runs of a study: the product of the varied parameters. Each --vary gives one axis:
//   NAME=a:b:step   a grid from a to b (b included when it lies on the grid)
//   NAME=x,y,z      a list (values are scene expressions, passed to --set as written)
//   NAME=x          a single value
//   NAME=random(lo,hi)   uniform samples; all random parameters form one axis of
//                        --samples N draws from a generator seeded with --seed
//   @FILE.csv       a table: its header names the parameters, each row is one set
// The last axis varies fastest; run i is the i-th combination (0-based).
#pragma once
#include <string>
#include <vector>

namespace slidebeam::study {

struct Plan {
  std::vector<std::string> names;                ///< parameters, in column order
  std::vector<std::vector<std::string>> values;  ///< per run, one value per name
};

/// Throws InputError naming the spec for malformed input, a parameter varied twice, or
/// more than `maxRuns` runs.
Plan makePlan(const std::vector<std::string>& vary, int samples, unsigned long seed, long maxRuns = 10'000'000);

}  // namespace slidebeam::study
