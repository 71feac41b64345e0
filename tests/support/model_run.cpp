#include "tests/support/model_run.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "apps/run.h"
#include "core/errors.h"
#include "scene/standard_tags.h"

namespace slidebeam::test {

std::vector<double> Csv::col(const std::string& name) const {
  const int j = column(name);
  if (j < 0) throw std::runtime_error("sensors.csv has no column '" + name + "'");
  std::vector<double> v;
  for (const auto& r : rows) v.push_back(r[j]);
  return v;
}

Csv readCsv(const std::string& path) {
  try {
    return {readCsvTable(path)};
  } catch (const InputError& e) {
    throw std::runtime_error(e.what());
  }
}

long readCsvIfValid(const std::string& path) {
  try {
    return static_cast<long>(readCsv(path).size());
  } catch (const std::exception&) {
    return -1;
  }
}

std::string formatNumber(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::string sourcePath(const std::string& rel) { return std::string(SLIDEBEAM_SOURCE_DIR) + "/" + rel; }

std::string tempDir(const std::string& prefix) {
  std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  return tmpl;
}

Csv runModel(const std::string& model, const Overrides& overrides, std::string* outDir) {
  RunOptions o;
  o.scene = sourcePath(model);
  o.outDir = tempDir("sb-test");
  o.overrides = overrides;
  o.quiet = true;
  const int code = runScene(o, nullptr);
  if (code != 0) throw std::runtime_error(model + ": run exited with " + std::to_string(code));
  if (outDir) *outDir = o.outDir;
  return readCsv(o.outDir + "/sensors.csv");
}

double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

Scene loadModel(const std::string& model, const Overrides& overrides) {
  return loadScene(sourcePath(model), overrides, allTags());
}

Csv runLoaded(Scene& scene, std::string* outDir) {
  RunOptions o;
  o.scene = scene.file;
  o.outDir = tempDir("sb-test");
  o.quiet = true;
  const int code = runLoadedScene(scene, o, nullptr);
  if (code != 0) throw std::runtime_error(scene.file + ": run exited with " + std::to_string(code));
  if (outDir) *outDir = o.outDir;
  return readCsv(o.outDir + "/sensors.csv");
}

EigenResult modesOf(Scene& scene) {
  const RunResult r = scene.model.run();
  if (!r.ok()) throw std::runtime_error(scene.file + ": run failed: " + r.reason);
  for (auto it = scene.model.analyses().rbegin(); it != scene.model.analyses().rend(); ++it)
    if (const auto* e = dynamic_cast<const EigenAnalysis*>(it->get())) return e->result();
  throw std::runtime_error(scene.file + ": no <eigen> analysis");
}

EigenResult modesOf(const std::string& model, const Overrides& overrides) {
  Scene sc = loadModel(model, overrides);
  return modesOf(sc);
}

}  // namespace slidebeam::test
