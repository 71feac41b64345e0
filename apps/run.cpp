#include "apps/run.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/progress.h"
#include "apps/register_all.h"
#include "core/errors.h"

namespace fs = std::filesystem;

namespace slidebeam {
namespace {

std::string jsonString(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\', r += c;
    else if (c == '\n') r += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) r += ' ';
    else r += c;
  }
  return r + "\"";
}

// run.json: the status of the run next to its outputs (completed, failed, interrupted,
// or running while it goes on), with the reason, the last time reached and the counts.
void writeStatus(const std::string& dir, const std::string& status, const std::string& reason, double t,
                 const RunCounters& c, double wall, const std::string& scene, const std::string& csv,
                 const std::string& pvd) {
  const std::string path = dir + "/run.json", tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "  \"time\": %.12g,\n  \"steps\": %ld,\n  \"loadSteps\": %ld,\n  \"newtonIterations\": %ld,\n"
                  "  \"jacobianUpdates\": %ld,\n  \"stepHalvings\": %ld,\n  \"wallSeconds\": %.6g,\n  \"solverSeconds\": %.6g,\n",
                  t, c.steps, c.loadSteps, c.newtonIterations, c.jacobianUpdates, c.halvings, wall, c.solverSeconds);
    f << "{\n  \"status\": " << jsonString(status) << ",\n  \"reason\": " << jsonString(reason) << ",\n"
      << "  \"scene\": " << jsonString(scene) << ",\n" << buf << "  \"sensors\": " << jsonString(csv)
      << ",\n  \"pvd\": " << jsonString(pvd) << "\n}\n";
  }
  fs::rename(tmp, path);
}

std::string prepareOutputDir(const RunOptions& opt, const Scene& scene) {
  const std::string dir = opt.outDir.empty() ? "output/" + scene.stem : opt.outDir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("output directory '" + dir + "' cannot be created: " + ec.message());
  const std::string probe = dir + "/.write-test";
  {
    std::ofstream f(probe);
    if (!f) throw InputError("output directory '" + dir + "' is not writable");
  }
  fs::remove(probe, ec);
  return dir;
}

}  // namespace

int checkScene(const std::string& path, const Overrides& overrides) {
  try {
    Scene s = loadScene(path, overrides, allTags());
    std::printf("%s: ok (%d unknowns: %d coordinates, %d multipliers; %d driven; %zu sensors; %zu analyses)\n",
                path.c_str(), s.system->nUnknowns(), s.system->dofs().nFree(), s.system->dofs().nMult(),
                s.system->dofs().nDriven(), s.sensors.size(), s.analyses.size());
    return kOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kInputError;
  }
}

int runScene(const RunOptions& opt, const std::atomic<bool>* stop) {
  Scene scene;
  try {
    scene = loadScene(opt.scene, opt.overrides, allTags());
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kInputError;
  }
  return runLoadedScene(scene, opt, stop);
}

int runLoadedScene(Scene& scene, const RunOptions& opt, const std::atomic<bool>* stop) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  std::string dir;
  std::unique_ptr<Output> out;
  try {
    dir = prepareOutputDir(opt, scene);
    scene.output.dir = dir;
    scene.output.stem = scene.stem;
    scene.output.allLoadSteps = opt.allLoadSteps;
    out = std::make_unique<Output>(*scene.system, scene.sensors, scene.output);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kInputError;
  }
  const double setup = wall();
  RunControl rc;
  rc.stop = stop;
  State s = scene.system->makeState(scene.t0);
  writeStatus(dir, "running", "", s.t, rc.counters, wall(), opt.scene, out->csvPath(), out->pvdPath());
  std::string status = "completed", reason;
  int code = kOk;
  try {
    for (auto& a : scene.analyses) {
      Progress bar(opt.quiet, a->kind());
      rc.progress = [&](double f, double t) { bar.update(f, t); };
      const bool complete = a->run(scene, s, *out, rc);
      bar.done();
      if (!complete) {
        status = "interrupted";
        reason = "stopped by a signal";
        code = kInterrupted;
        break;
      }
    }
  } catch (const NumericalError& e) {
    status = "failed";
    reason = e.what();
    code = kNumericalError;
    std::fprintf(stderr, "\nslidebeam: numerical failure at t = %.9g s: %s\n", e.time(), e.what());
  } catch (const InputError& e) {
    status = "failed";
    reason = e.what();
    code = kInputError;
    std::fprintf(stderr, "\n%s\n", e.what());
  } catch (const std::exception& e) {
    status = "failed";
    reason = e.what();
    code = kOtherError;
    std::fprintf(stderr, "\nslidebeam: error: %s\n", e.what());
  }
  try {
    out->finish(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slidebeam: writing the final frame failed: %s\n", e.what());
    if (code == kOk) code = kOtherError;
  }
  writeStatus(dir, status, reason, s.t, rc.counters, wall(), opt.scene, out->csvPath(), out->pvdPath());
  if (!opt.quiet) {
    const auto& c = rc.counters;
    std::printf("%s: %s at t = %.6g s\n", scene.name.c_str(), status.c_str(), s.t);
    std::printf("  steps %ld, load steps %ld, Newton iterations %ld, Jacobian updates %ld, step halvings %ld\n",
                c.steps, c.loadSteps, c.newtonIterations, c.jacobianUpdates, c.halvings);
    std::printf("  wall time %.3f s (set-up %.3f s, solver %.3f s, output %.3f s)\n", wall(), setup, c.solverSeconds,
                std::max(0.0, wall() - setup - c.solverSeconds));
    std::printf("  sensors: %s (%ld rows)\n  ParaView: %s (%d frames)\n  status: %s/run.json\n", out->csvPath().c_str(),
                out->rows(), out->pvdPath().c_str(), out->frames(), dir.c_str());
  }
  return code;
}

}  // namespace slidebeam
