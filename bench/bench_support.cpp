#include "bench/bench_support.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "scene/standard_tags.h"
#include "solvers/analysis.h"

namespace slidebeam::bench {

Scene load(const std::string& rel, const Overrides& o) {
  return loadScene(std::string(SLIDEBEAM_SOURCE_DIR) + "/" + rel, o, allTags());
}

double run(Scene& scene, RunCounters* counters, std::string* outDir) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "sb-bench-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  RunSettings rs;
  rs.outDir = tmpl;
  rs.stem = scene.stem;
  const RunResult r = scene.model.run(rs);
  if (!r.ok()) throw std::runtime_error("run did not complete: " + r.reason);
  if (counters) *counters = r.counters;
  if (outDir) *outDir = tmpl;
  return r.counters.solverSeconds;
}

double lastValue(const std::string& outDir, const std::string& column) {
  std::ifstream f(outDir + "/sensors.csv");
  std::string header, line, last;
  std::getline(f, header);
  while (std::getline(f, line)) last = line;
  std::stringstream hs(header), ls(last);
  std::string h, v;
  while (std::getline(hs, h, ',') && std::getline(ls, v, ','))
    if (h == column) return std::stod(v);
  throw std::runtime_error("no column " + column);
}

}  // namespace slidebeam::bench
