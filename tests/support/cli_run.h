// Running the slidebeam program from tests, as a user would, and scene files on disk.
#pragma once
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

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

/// A beam "b" of 8 elements from (0, 0) to (1, 0), clamped at xi = 0 (EA = GA = 1e4,
/// EI = 1): the scene body most robustness tests build on.
extern const std::string kClampedBeam;
/// Writes `<scene>` kClampedBeam `body` `</scene>` to a fresh file; returns its path.
std::string beamScene(const std::string& body);

/// Starts `slidebeam ARGS...` in a child process (stdout and stderr to /dev/null) after
/// running `inChild` there (resource limits, signal dispositions); returns its pid.
pid_t startSlidebeam(const std::vector<std::string>& args, const std::function<void()>& inChild = {});
/// Waits for `pid`; its exit code, or −(the signal) when a signal killed it (so that 130
/// means an exit with 130, never a death by SIGINT).
int waitExit(pid_t pid);

}  // namespace slidebeam::test
