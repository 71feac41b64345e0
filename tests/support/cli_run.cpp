#include "tests/support/cli_run.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "tests/support/model_run.h"

namespace slidebeam::test {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  return std::string((std::istreambuf_iterator<char>(f)), {});
}

CliResult runCli(const std::string& scene, const std::string& args) {
  const std::string dir = tempDir("sb-rob");
  const std::string cmd = std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam run '" + scene + "' --quiet --out " + dir +
                          " " + args + " 2> " + dir + "/err.txt";
  const int s = std::system(cmd.c_str());
  return {WEXITSTATUS(s), slurp(dir + "/err.txt"), slurp(dir + "/run.json"), dir};
}

std::string writeScene(const std::string& xml, const std::string& name) {
  const std::string p = tempDir("sb-scene") + "/" + name;
  std::ofstream(p) << xml;
  return p;
}

}  // namespace slidebeam::test
