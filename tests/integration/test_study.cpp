// `slidebeam study` as a user runs it: local processes, MPI ranks, failed runs, resume,
// and the agreement of every row with the same run made by `slidebeam run --set`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/study/reduction.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

const std::string kExe = std::string(SLIDEBEAM_BINARY_DIR) + "/slidebeam";
const std::string kCantilever = test::sourcePath("models/benchmarks/cantilever_tip_load.xml");

int sh(const std::string& cmd) { return WEXITSTATUS(std::system(cmd.c_str())); }

std::string slurp(const std::string& p) {
  std::ifstream f(p);
  return std::string((std::istreambuf_iterator<char>(f)), {});
}

// study.csv without its time columns (the last two), one string per row.
std::vector<std::string> withoutTimes(const std::string& csv) {
  std::vector<std::string> rows;
  std::stringstream ss(slurp(csv));
  std::string line;
  while (std::getline(ss, line)) {
    for (int k = 0; k < 2; ++k) line = line.substr(0, line.rfind(','));
    rows.push_back(line);
  }
  return rows;
}

const std::string kStudyArgs =
    " --vary k=0.5:2:0.5 --vary n=8,16 --reduce 'tip=last(tip.u2)'"
    " --reduce 'theta=min(tip.theta)' --quiet";

TEST(Study, TwoLocalProcessesGiveTheRunsOneByOne) {
  const std::string dir = test::tempDir("sb-study");
  ASSERT_EQ(sh(kExe + " study " + kCantilever + kStudyArgs + " -j 2 --out " + dir), 0);
  const test::Csv c = test::readCsv(dir + "/study.csv");
  ASSERT_EQ(c.size(), 8u);
  const auto run = c.col("run"), k = c.col("k"), n = c.col("n"), tip = c.col("tip"), theta = c.col("theta");
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(run[i], static_cast<double>(i));  // ordered by run index
    const test::Csv one = test::runModel("models/benchmarks/cantilever_tip_load.xml",
                                         {{"k", test::formatNumber(k[i])}, {"n", test::formatNumber(n[i])}});
    EXPECT_NEAR(tip[i], one.col("tip.u2").back(), 1e-11 * std::abs(tip[i]));  // 12 digits in both files
    EXPECT_NEAR(theta[i], one.col("tip.theta").back(), 1e-11 * std::abs(theta[i]));
  }
  // One process gives the same file apart from the times.
  const std::string one = test::tempDir("sb-study1");
  ASSERT_EQ(sh(kExe + " study " + kCantilever + kStudyArgs + " -j 1 --out " + one), 0);
  EXPECT_EQ(withoutTimes(dir + "/study.csv"), withoutTimes(one + "/study.csv"));
  const std::string json = slurp(dir + "/study.json");
  EXPECT_NE(json.find("\"scene_hash\""), std::string::npos);
  EXPECT_NE(json.find("k=0.5:2:0.5"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/runs/3/sensors.csv"));  // --keep sensors (default)
  EXPECT_FALSE(std::filesystem::exists(dir + "/runs/3/log.txt"));
}

TEST(Study, MpiRanksGiveTheSameStudy) {
#ifndef SLIDEBEAM_TEST_MPI
  GTEST_SKIP() << "built without MPI (libopenmpi-dev): studies run locally only";
#else
  const std::string local = test::tempDir("sb-study-local"), mpi = test::tempDir("sb-study-mpi");
  ASSERT_EQ(sh(kExe + " study " + kCantilever + kStudyArgs + " -j 2 --out " + local), 0);
  ASSERT_EQ(sh(std::string(SLIDEBEAM_MPIEXEC) + " -n 3 --oversubscribe --allow-run-as-root " + kExe + " study " +
               kCantilever + kStudyArgs + " --out " + mpi + " > " + mpi + "/mpirun.txt 2>&1"),
            0)
      << slurp(mpi + "/mpirun.txt");
  EXPECT_EQ(withoutTimes(local + "/study.csv"), withoutTimes(mpi + "/study.csv"));
#endif
}

TEST(Study, AFailingRunIsRecordedAndTheRestCompletes) {
  const std::string dir = test::tempDir("sb-study-fail");
  ASSERT_EQ(sh(kExe + " study " + kCantilever + " --vary n=8,0,16 --reduce 'tip=last(tip.u2)' --quiet --out " + dir),
            0);
  const test::Csv c = test::readCsv(dir + "/study.csv");
  ASSERT_EQ(c.size(), 3u);
  const std::string text = slurp(dir + "/study.csv");
  EXPECT_NE(text.find("1,0,failed,2,"), std::string::npos) << text;
  EXPECT_NE(text.find("attribute 'elements'"), std::string::npos) << text;  // the run's own message
  EXPECT_EQ(c.col("exit_code")[0], 0);
  EXPECT_EQ(c.col("exit_code")[2], 0);
  EXPECT_TRUE(std::isnan(c.col("tip")[1]));
}

TEST(Study, BadReductionsAreRejectedBeforeAnyRun) {
  const std::string dir = test::tempDir("sb-study-bad");
  const std::string err = dir + "/err.txt";
  EXPECT_EQ(
      sh(kExe + " study " + kCantilever + " --vary n=8,16 --reduce 'peak=max(tip.u9)' --out " + dir + " 2> " + err), 2);
  EXPECT_NE(slurp(err).find("--reduce peak=max(tip.u9)"), std::string::npos) << slurp(err);
  EXPECT_FALSE(std::filesystem::exists(dir + "/study.csv"));
  EXPECT_EQ(sh(kExe + " study " + kCantilever + " --vary nn=8,16 --out " + dir + " 2> " + err), 2);
  EXPECT_NE(slurp(err).find("no parameter 'nn'"), std::string::npos) << slurp(err);
}

TEST(Study, InterruptedStudyIsValidAndResumeRunsOnlyWhatIsMissing) {
  const std::string dir = test::tempDir("sb-study-resume");
  const std::string scene = test::sourcePath("models/paper/sliding_spaghetti.xml");
  // One argument list for the run that is interrupted and for the command that resumes it.
  const std::vector<std::string> args = {kExe,      "study",   scene,       "--vary",   "tEnd=0.2:2.4:0.2", "--set",
                                         "n_in=20", "--set",   "n_out=100", "--reduce", "tip=last(tip.u2)", "-j",
                                         "1",       "--quiet", "--out",     dir};
  std::string command;
  std::vector<char*> argv;  // built before fork: the child only calls execv
  for (const std::string& a : args) {
    command += "'" + a + "' ";
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  // A child process of its own, so that the test can interrupt it (SIGINT) mid-study.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execv(kExe.c_str(), argv.data());
    _exit(127);
  }
  // Interrupt once the first runs are recorded.
  for (int w = 0; w < 600 && test::readCsvIfValid(dir + "/study.csv") < 2; ++w)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const test::Csv part = test::readCsv(dir + "/study.csv");  // valid CSV with a header
  ASSERT_GE(part.size(), 2u);
  ASSERT_LT(part.size(), 12u);
  const auto firstWall = part.col("wall_seconds");
  ASSERT_EQ(sh(command + "--resume"), 0);
  const test::Csv all = test::readCsv(dir + "/study.csv");
  ASSERT_EQ(all.size(), 12u);
  for (double e : all.col("exit_code")) EXPECT_EQ(e, 0);
  // Runs completed before the interruption were kept as they were, not run again.
  const auto wall = all.col("wall_seconds"), status0 = part.col("exit_code");
  for (std::size_t i = 0; i < part.size(); ++i)
    if (status0[i] == 0) {
      EXPECT_EQ(wall[i], firstWall[i]) << "run " << i;
    }
}

}  // namespace
}  // namespace slidebeam
