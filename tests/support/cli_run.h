// Running the slidebeam program from tests, as a user would, and scene files on disk.
#pragma once
#include <string>

namespace slidebeam::test {

struct CliResult {
  int code;
  std::string err, runJson, dir;
};

/// `slidebeam run SCENE --quiet --out <fresh dir> ARGS`; stderr and run.json read back.
CliResult runCli(const std::string& scene, const std::string& args = "");
/// Writes `xml` to a fresh scene file named `name` and returns its path.
std::string writeScene(const std::string& xml, const std::string& name = "scene.xml");
/// The contents of a file ("" if it cannot be read).
std::string slurp(const std::string& path);

}  // namespace slidebeam::test
