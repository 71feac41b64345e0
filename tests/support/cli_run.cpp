#include "tests/support/cli_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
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

const std::string kClampedBeam =
    R"(<beam name="b" start="0 0" end="1 0" elements="8" EA="1e4" GA="1e4" EI="1" rhoA="1" rhoI="1e-3"/>
       <fix beam="b" xi="0" coordinates="u1 u2 theta"/>)";

std::string beamScene(const std::string& body) { return writeScene("<scene>" + kClampedBeam + body + "</scene>"); }

pid_t startSlidebeam(const std::vector<std::string>& args, const std::function<void()>& inChild) {
  const std::string exe = std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam";
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (inChild) inChild();
  std::freopen("/dev/null", "w", stderr);
  std::freopen("/dev/null", "w", stdout);
  std::vector<std::string> a{exe};
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& x : a) argv.push_back(x.data());
  argv.push_back(nullptr);
  execv(exe.c_str(), argv.data());
  _exit(127);
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

}  // namespace slidebeam::test
