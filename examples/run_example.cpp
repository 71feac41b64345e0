#include <cstdio>
#include <filesystem>

#include "examples/examples.h"

namespace slidebeam::examples {

int runExample(Model& m, const std::string& name) {
  const std::string dir = "output/" + name;
  std::filesystem::create_directories(dir);
  RunSettings s;
  s.outDir = dir;
  s.stem = name;
  s.keepTable = false;
  const RunResult r = m.run(s);
  std::printf("%s: %s at t = %.6g s (%ld rows in %s, %d frames in %s)%s%s\n", name.c_str(),
              r.ok() ? "completed" : "failed", r.time, r.rows, r.csvPath.c_str(), r.frames, r.pvdPath.c_str(),
              r.reason.empty() ? "" : ": ", r.reason.c_str());
  return r.ok() ? 0 : 1;
}

}  // namespace slidebeam::examples
