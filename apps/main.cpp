// The slidebeam command-line program: `slidebeam run SCENE` and `slidebeam check SCENE`.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>

#include "apps/run.h"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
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
      out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    }
    return true;
  };
  if (*check) {
    slidebeam::Overrides ov;
    if (!parseSets(checkSets, ov)) return slidebeam::kInputError;
    return slidebeam::checkScene(checkPath, ov);
  }
  if (!parseSets(sets, ro.overrides)) return slidebeam::kInputError;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  return slidebeam::runScene(ro, &g_stop);
}
