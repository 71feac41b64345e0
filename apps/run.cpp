#include "apps/run.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "apps/json_text.h"
#include "apps/progress.h"
#include "apps/stop_signal.h"
#include "core/errors.h"
#include "scene/standard_tags.h"

namespace fs = std::filesystem;

namespace slidebeam {
namespace {

// run.json: the status of the run next to its outputs (completed, failed, interrupted,
// or running while it goes on), with the reason, the last time reached and the counts.
std::string statusJson(const std::string& status, const std::string& reason, double t, const RunCounters& c,
                       double wall, const std::string& scene, const std::string& csv, const std::string& pvd) {
  std::ostringstream body;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "  \"time\": %.12g,\n  \"steps\": %ld,\n  \"loadSteps\": %ld,\n  \"newtonIterations\": %ld,\n"
                "  \"jacobianUpdates\": %ld,\n  \"borderUpdates\": %ld,\n  \"residualEvaluations\": %ld,\n  "
                "\"stepHalvings\": %ld,\n  \"wallSeconds\": %.6g,\n"
                "  \"solverSeconds\": %.6g,\n",
                t, c.steps, c.loadSteps, c.newtonIterations, c.jacobianUpdates, c.borderUpdates, c.residualEvaluations,
                c.halvings, wall, c.solverSeconds);
  body << "{\n  \"status\": " << jsonString(status) << ",\n  \"reason\": " << jsonString(reason) << ",\n"
       << "  \"scene\": " << jsonString(scene) << ",\n"
       << buf;
  // Path following: why the path ended, and the critical points met on it.
  if (!c.pathStop.empty() || !c.criticalPoints.empty()) {
    body << "  \"pathStop\": " << jsonString(c.pathStop) << ",\n  \"criticalPoints\": [";
    for (std::size_t i = 0; i < c.criticalPoints.size(); ++i) {
      const PathEvent& e = c.criticalPoints[i];
      std::snprintf(buf, sizeof buf,
                    "%s\n    {\"kind\": \"%s\", \"increment\": %d, \"lambda\": %.12g, \"path\": %.12g}", i ? "," : "",
                    e.kind.c_str(), e.increment, e.lambda, e.path);
      body << buf;
    }
    body << (c.criticalPoints.empty() ? "],\n" : "\n  ],\n");
  }
  // The audit of Newton's accepted iterates (SLIDEBEAM_AUDIT_NEWTON=1), when it ran.
  if (c.auditedAccepts > 0) {
    std::snprintf(buf, sizeof buf,
                  "  \"auditedAccepts\": %ld,\n  \"auditBeyondTolerance\": %ld,\n  \"auditMaxDistance\": %.6g,\n",
                  c.auditedAccepts, c.auditBeyondTolerance, c.auditMaxDistance);
    body << buf;
  }
  // Topology events (docs/theory.md §T-14): how many, their energy change, and what each did.
  // and the largest constraint violations a (re)start moved the positions and velocities off.
  std::snprintf(buf, sizeof buf,
                "  \"topologyEvents\": %ld,\n  \"transferEnergy\": %.12g,\n  \"projectedViolation\": %.6g,\n"
                "  \"projectedRateViolation\": %.6g,\n  \"topologyLog\": [",
                c.topologyEvents, c.transferEnergy, c.projectedViolation, c.projectedRateViolation);
  body << buf;
  for (std::size_t i = 0; i < c.topologyLog.size(); ++i)
    body << (i ? "," : "") << "\n    " << jsonString(c.topologyLog[i]);
  body << (c.topologyLog.empty() ? "],\n" : "\n  ],\n");
  body << "  \"sensors\": " << jsonString(csv) << ",\n  \"pvd\": " << jsonString(pvd) << "\n}\n";
  return body.str();
}

bool writeStatus(const std::string& dir, const std::string& status, const std::string& reason, double t,
                 const RunCounters& c, double wall, const std::string& scene, const std::string& csv,
                 const std::string& pvd) {
  const std::string path = dir + "/run.json", tmp = path + ".tmp";
  const std::string body = statusJson(status, reason, t, c, wall, scene, csv, pvd);
  // Written whole to a temporary and renamed over run.json: a failed write (a full disk,
  // a directory in the way, the output directory removed) keeps the previous run.json.
  bool ok;
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << body;
    f.flush();
    ok = static_cast<bool>(f);
  }
  std::error_code ec;
  if (ok) fs::rename(tmp, path, ec);
  if (!ok || ec) {
    fs::remove(tmp, ec);
    std::fprintf(stderr, "slidebeam: %s could not be written; the previous run.json, if any, is kept\n", path.c_str());
    return false;
  }
  return true;
}

// An exclusive lock on DIR/.slidebeam.lock while a run writes to DIR: a second run into
// the same directory is refused. Released when the run ends (or the process dies).
class OutputLock {
 public:
  OutputLock() = default;
  explicit OutputLock(const std::string& dir) {
    const std::string lock = dir + "/.slidebeam.lock";
    fd_ = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError("output directory '" + dir + "': cannot create " + lock);
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      close(fd_);
      fd_ = -1;
      throw InputError("output directory '" + dir + "' is in use by another slidebeam run; use another --out");
    }
  }
  ~OutputLock() {
    if (fd_ >= 0) close(fd_);
  }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  OutputLock& operator=(OutputLock&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }

 private:
  int fd_ = -1;
};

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

// The CLI's view of a run: a progress bar per analysis, and run.json "running" once the
// output is open.
class CliObserver final : public RunObserver {
 public:
  CliObserver(const RunOptions& opt, std::string dir, std::function<double()> wall)
      : opt_(opt), dir_(std::move(dir)), wall_(std::move(wall)) {}
  void started(const Output& out, const State& s) override {
    csv_ = out.csvPath();
    pvd_ = out.pvdPath();
    setup_ = wall_();
    writeStatus(dir_, "running", "", s.t, RunCounters{}, wall_(), opt_.scene, csv_, pvd_);
    // From here a signal ends the run after its step, or inside it after the grace period.
    char reason[256];
    std::snprintf(reason, sizeof reason,
                  "stopped by a signal inside a step that had not ended %g s later; sensors.csv and the listed "
                  "frames hold what was written before; the counters were not recorded",
                  stopGraceSeconds());
    stopOnSignalWhileSolving(dir_ + "/run.json",
                             statusJson("interrupted", reason, s.t, RunCounters{}, wall_(), opt_.scene, csv_, pvd_),
                             "\nslidebeam: stopped by a signal inside a step (it had not ended within the grace "
                             "period); the output written before is complete\n");
    isStarted_ = true;
  }
  void analysisStarted(const Analysis& a) override { bar_ = std::make_unique<Progress>(opt_.quiet, a.name()); }
  void progress(double f, double t) override {
    if (bar_) bar_->update(f, t);
  }
  void analysisFinished(const Analysis&) override {
    if (bar_) bar_->done();
    bar_.reset();
  }
  bool isStarted() const { return isStarted_; }
  double setupSeconds() const { return setup_; }
  const std::string& csv() const { return csv_; }
  const std::string& pvd() const { return pvd_; }

 private:
  const RunOptions& opt_;
  std::string dir_, csv_, pvd_;
  std::function<double()> wall_;
  std::unique_ptr<Progress> bar_;
  double setup_ = 0;
  bool isStarted_ = false;
};

const char* statusName(RunStatus s) {
  switch (s) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Interrupted: return "interrupted";
    default: return "failed";
  }
}

}  // namespace

int checkScene(const std::string& path, const Overrides& overrides) {
  try {
    Scene s = loadScene(path, overrides, allTags());
    const System& sys = s.model.system();
    // The initial state is part of the scene: its checks (joints that meet, guides on
    // their beam's line, finite initial fields) run here too, with their lines.
    (void)s.model.initialState();
    std::printf("%s: ok (%d unknowns: %d coordinates, %d multipliers; %d driven; %zu sensors; %zu analyses)\n",
                path.c_str(), sys.nUnknowns(), sys.dofs().nFree(), sys.dofs().nMult(), sys.dofs().nDriven(),
                s.model.sensors().size(), s.model.analyses().size());
    return kOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kInputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", path.c_str(), describe(e).c_str());
    return kOtherError;
  }
}

int runScene(const RunOptions& opt, const std::atomic<bool>* stop) {
  exitOnSignalDuringSetup("", "", "slidebeam: stopped by a signal while reading the scene; nothing was run\n");
  Scene scene;
  try {
    scene = loadScene(opt.scene, opt.overrides, allTags());
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kInputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", opt.scene.c_str(), describe(e).c_str());
    return kOtherError;
  }
  return runLoadedScene(scene, opt, stop);
}

int runLoadedScene(Scene& scene, const RunOptions& opt, const std::atomic<bool>* stop) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [wall0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  std::string dir;
  OutputLock lock;
  try {
    dir = prepareOutputDir(opt, scene);
    lock = OutputLock(dir);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kInputError;
  }
  // The status is claimed before anything is touched: when run.json cannot be written
  // (a full disk) nothing runs, and the earlier outputs stay as they were; when it fails
  // later, run.json keeps saying "running", never an earlier run's "completed".
  if (!writeStatus(dir, "running", "", scene.model.startTime(), RunCounters{}, wall(), opt.scene, "", "")) {
    std::fprintf(stderr, "slidebeam: nothing was run, the outputs in %s are untouched\n", dir.c_str());
    return kOtherError;
  }
  exitOnSignalDuringSetup(dir + "/run.json",
                          statusJson("interrupted", "stopped by a signal during set-up", scene.model.startTime(),
                                     RunCounters{}, 0.0, opt.scene, "", ""),
                          "slidebeam: stopped by a signal during set-up; nothing was solved\n");
  CliObserver obs(opt, dir, wall);
  RunSettings rs;
  rs.outDir = dir;
  rs.stem = scene.stem;
  rs.allLoadSteps = opt.allLoadSteps;
  rs.stop = stop;
  rs.keepTable = false;  // the CLI reads nothing back: rows live in sensors.csv only
  rs.observer = &obs;
  const RunResult r = scene.model.run(rs);
  int code = kOk;
  switch (r.failure) {
    case FailureKind::None: code = r.status == RunStatus::Interrupted ? kInterrupted : kOk; break;
    case FailureKind::Input: code = kInputError; break;
    case FailureKind::Numerical: code = kNumericalError; break;
    case FailureKind::Other: code = kOtherError; break;
  }
  if (!obs.isStarted()) {  // the output could not be opened or the initial state is invalid
    std::fprintf(stderr, "%s\n", r.reason.c_str());
    writeStatus(dir, "failed", r.reason, r.time, r.counters, wall(), opt.scene, "", "");
    return code;
  }
  if (r.status == RunStatus::Interrupted)
    std::fprintf(stderr, "\nslidebeam: stopped by a signal at t = %.9g s; the output up to there is complete\n",
                 r.time);
  if (r.failure == FailureKind::Numerical)
    std::fprintf(stderr, "\nslidebeam: numerical failure at t = %.9g s: %s\n", r.failureTime, r.reason.c_str());
  else if (r.failure == FailureKind::Input)
    std::fprintf(stderr, "\n%s\n", r.reason.c_str());
  else if (r.failure == FailureKind::Other)
    std::fprintf(stderr, "\nslidebeam: error: %s\n", r.reason.c_str());
  if (!writeStatus(dir, statusName(r.status), r.reason, r.time, r.counters, wall(), opt.scene, obs.csv(), obs.pvd()) &&
      code == kOk)
    code = kOtherError;
  if (!opt.quiet) {
    const auto& c = r.counters;
    std::printf("%s: %s at t = %.6g s\n", scene.name.c_str(), statusName(r.status), r.time);
    std::printf("  steps %ld, load steps %ld, Newton iterations %ld, Jacobian updates %ld, step halvings %ld\n",
                c.steps, c.loadSteps, c.newtonIterations, c.jacobianUpdates, c.halvings);
    if (c.topologyEvents > 0)
      std::printf("  topology events %ld (re-referencing, domain deaths and births), energy change %.6g J\n",
                  c.topologyEvents, c.transferEnergy);
    std::printf("  wall time %.3f s (set-up %.3f s, solver %.3f s, output %.3f s)\n", wall(), obs.setupSeconds(),
                c.solverSeconds, std::max(0.0, wall() - obs.setupSeconds() - c.solverSeconds));
    std::printf("  sensors: %s (%ld rows)\n  ParaView: %s (%d frames)\n  status: %s/run.json\n", obs.csv().c_str(),
                r.rows, obs.pvd().c_str(), r.frames, dir.c_str());
  }
  return code;
}

}  // namespace slidebeam
