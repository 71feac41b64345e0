// Models larger than the machine or than a user's patience: a step that outlasts the
// grace period after a signal ends inside it (apps/stop_signal.h), and a model that needs
// more memory than the process may have fails with a message instead of being killed by
// the kernel (apps/memory_limit.h). Built on a static cantilever of 10⁶ elements
// (3·10⁶ unknowns): about 1.3 GB to build, 2.7 GB to solve, a single step of seconds.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "apps/memory_limit.h"
#include "apps/run.h"
#include "tests/support/cli_run.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

const std::string kMillionElements =
    "<scene><beam name=\"b\" start=\"0 0\" end=\"1 0\" elements=\"1e6\" EA=\"1e4\" GA=\"1e4\" EI=\"1\" rhoA=\"1\" "
    "rhoI=\"1e-3\"/><fix beam=\"b\" xi=\"0\" coordinates=\"u1 u2 theta\"/><pointLoad beam=\"b\" xi=\"1\" F2=\"-1\"/>"
    "<static/></scene>";

// "Max address space" of a running process [bytes], or −1 for unlimited or unreadable.
double addressSpaceLimit(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/limits");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("Max address space", 0) == 0) {
      std::istringstream s(line.substr(17));
      std::string soft;
      s >> soft;
      return soft == "unlimited" ? -1.0 : std::strtod(soft.c_str(), nullptr);
    }
  return -1.0;
}

TEST(RobustnessLargeModels, AStepThatOutlastsTheGracePeriodEndsInsideIt) {
  const std::string scene = test::writeScene(kMillionElements, "million.xml");
  const std::string dir = test::tempDir("sb-grace");
  const pid_t pid =
      test::startSlidebeam({"run", scene, "--quiet", "--out", dir}, [] { setenv("SLIDEBEAM_STOP_GRACE", "1", 1); });
  ASSERT_GE(pid, 0);
  // Solving has started once run.json names the sensors file (written with the output).
  const auto t0 = std::chrono::steady_clock::now();
  while (test::slurp(dir + "/run.json").find("\"sensors\": \"/") == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  // The program limited its own address space to what the machine can hold.
  const double limit = addressSpaceLimit(pid);
  EXPECT_GT(limit, 0.0) << "RLIMIT_AS left unlimited";
  EXPECT_LE(limit, static_cast<double>(usableMemoryBytes()) + 2.0 * (1u << 30));
  kill(pid, SIGINT);
  EXPECT_EQ(test::waitExit(pid), kInterrupted);
  const std::string json = test::slurp(dir + "/run.json");
  EXPECT_NE(json.find("\"status\": \"interrupted\""), std::string::npos) << json;
  EXPECT_NE(json.find("inside a step"), std::string::npos) << json;  // the grace period ended it
  // Nothing torn or temporary is left beside the outputs, and what is there reads back.
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    EXPECT_NE(e.path().extension(), ".vtu") << e.path() << ": no frame was complete before the signal";
  }
  EXPECT_NO_THROW(test::readCsv(dir + "/sensors.csv"));
}

TEST(RobustnessLargeModels, AModelThatNeedsMoreMemoryThanAllowedFailsWithAMessage) {
  const std::string scene = test::writeScene(kMillionElements, "million.xml");
  const std::string dir = test::tempDir("sb-oom");
  const std::string err = dir + "/stderr.txt";
  // A user's own limit of 1 GiB (ulimit -v), below what the model needs: the program
  // keeps it, and the allocation that does not fit fails.
  const std::string cmd = "ulimit -v 1048576 && exec " + std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam run " + scene +
                          " --quiet --out " + dir + " 2> " + err;
  EXPECT_EQ(WEXITSTATUS(std::system(("sh -c '" + cmd + "'").c_str())), kOtherError);
  EXPECT_NE(test::slurp(err).find("out of memory"), std::string::npos) << test::slurp(err);
  const std::string json = test::slurp(dir + "/run.json");
  if (!json.empty()) EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
}

}  // namespace
}  // namespace slidebeam
