// The slidebeam command-line program: `slidebeam run SCENE`, `slidebeam check SCENE` and
// `slidebeam study SCENE --vary ... --reduce ...`.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>

#include <unistd.h>

#include <climits>

#include "apps/memory_limit.h"
#include "apps/run.h"
#include "apps/stop_signal.h"
#include "apps/study/study.h"
#include "core/errors.h"

namespace {
std::atomic<bool> g_stop{false};
}  // namespace

namespace {
int cli(int argc, char** argv);
}  // namespace

// Nothing escapes: every error becomes a message and an exit code (never an abort).
int main(int argc, char** argv) {
  try {
    slidebeam::limitAddressSpaceToMemory();  // a model too big fails with a message, not SIGKILL
    return cli(argc, argv);
  } catch (const std::bad_alloc&) {  // describe()'s words, printed without allocating
    std::fprintf(stderr, "slidebeam: error: %s\n", slidebeam::kOutOfMemory);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slidebeam: error: %s\n", slidebeam::describe(e).c_str());
  } catch (...) {
    std::fprintf(stderr, "slidebeam: unknown error\n");
  }
  return slidebeam::kOtherError;
}

namespace {

int cli(int argc, char** argv) {
  CLI::App app{"slidebeam: sliding structures and axially moving beams"};
  app.require_subcommand(1);
  slidebeam::RunOptions ro;
  std::vector<std::string> sets;
  auto* run = app.add_subcommand("run", "run a scene");
  run->add_option("scene", ro.scene, "scene file (XML)")->required();
  run->add_option("--out", ro.outDir, "output directory (default output/<scene stem>)");
  run->add_option("--set", sets, "override a scene parameter, NAME=VALUE (repeatable)");
  run->add_flag("--quiet", ro.quiet, "no progress and no summary");
  run->add_flag("--all-load-steps", ro.allLoadSteps, "write every static load increment");
  std::string checkPath;
  std::vector<std::string> checkSets;
  auto* check = app.add_subcommand("check", "validate a scene without solving");
  check->add_option("scene", checkPath, "scene file (XML)")->required();
  check->add_option("--set", checkSets, "override a scene parameter, NAME=VALUE (repeatable)");
  slidebeam::study::StudyOptions so;
  std::vector<std::string> studySets;
  auto* study = app.add_subcommand("study", "run a scene over varied parameters and reduce every run to a row");
  study->add_option("scene", so.scene, "scene file (XML)")->required();
  study->add_option("--vary", so.vary, "NAME=a:b:step | NAME=x,y,z | NAME=random(lo,hi) | @TABLE.csv (repeatable)");
  study->add_option("--reduce", so.reduce, "NAME=EXPRESSION over sensor columns, e.g. peak=max(abs(mid.u2))");
  study->add_option("--out", so.outDir, "study directory (study.csv, study.json, runs/)")->required();
  study->add_option("-j,--jobs", so.jobs, "local processes (default: all cores)");
  study->add_option("--keep", so.keep,
                    "what to keep of each run: none, sensors (default: the CSV tables and run.json) or all");
  study->add_flag("--resume", so.resume, "skip the runs already in study.csv");
  study->add_option("--samples", so.samples, "number of random draws (with NAME=random(lo,hi))");
  study->add_option("--seed", so.seed, "seed of the random draws");
  study->add_option("--set", studySets, "override a scene parameter for every run, NAME=VALUE");
  study->add_flag("--quiet", so.quiet, "no progress");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : slidebeam::kInputError;
  }
  auto parseSets = [](const std::vector<std::string>& in, slidebeam::Overrides& out) {
    for (const auto& s : in) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::fprintf(stderr, "--set %s: expected NAME=VALUE\n", s.c_str());
        return false;
      }
      for (const auto& [name, value] : out)
        if (name == s.substr(0, eq)) {
          std::fprintf(stderr, "--set %s: '%s' is already set (to %s)\n", s.c_str(), name.c_str(), value.c_str());
          return false;
        }
      out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    }
    return true;
  };
  if (*check) {
    slidebeam::Overrides ov;
    if (!parseSets(checkSets, ov)) return slidebeam::kInputError;
    return slidebeam::checkScene(checkPath, ov);
  }
  if (*study) {
    if (!parseSets(studySets, so.sets)) return slidebeam::kInputError;
    char exe[PATH_MAX] = {0};
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    so.program = n > 0 ? std::string(exe, static_cast<std::size_t>(n)) : std::string(argv[0]);
    for (int i = 0; i < argc; ++i) so.command += (i ? " " : "") + std::string(argv[i]);
    slidebeam::installStopSignals(&g_stop);
    return slidebeam::study::runStudy(so, &g_stop);
  }
  if (!parseSets(sets, ro.overrides)) return slidebeam::kInputError;
  slidebeam::installStopSignals(&g_stop);
  return slidebeam::runScene(ro, &g_stop);
}

}  // namespace
