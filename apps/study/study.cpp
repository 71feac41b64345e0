#include "apps/study/study.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "apps/json_text.h"
#include "apps/study/study_run.h"
#include "core/errors.h"
#include "output/csv_writer.h"
#include "scene/standard_tags.h"

namespace fs = std::filesystem;

namespace slidebeam::study {
namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string number(double x) {
  if (!std::isfinite(x)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", x);
  return b;
}

// The value of "key" in a run.json written by slidebeam run (flat, one key per line).
std::string jsonValue(const std::string& text, const std::string& key) {
  const auto k = text.find("\"" + key + "\":");
  if (k == std::string::npos) return "";
  std::size_t i = k + key.size() + 3;
  while (i < text.size() && text[i] == ' ') ++i;
  if (i < text.size() && text[i] == '"') {
    std::string v;
    for (++i; i < text.size() && text[i] != '"'; ++i) {
      if (text[i] == '\\' && i + 1 < text.size()) ++i;
      v += text[i];
    }
    return v;
  }
  const auto e = text.find_first_of(",\n}", i);
  return text.substr(i, e - i);
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// FNV-1a, 64 bits: enough to tell whether study.csv belongs to this scene file.
std::string hashOf(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

void writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

}  // namespace

std::string encode(const RunRecord& r) {
  std::ostringstream os;
  os.precision(17);
  os << r.index << '\x1f' << r.status << '\x1f' << r.exitCode << '\x1f' << r.reason << '\x1f' << r.solverSeconds
     << '\x1f' << r.wallSeconds;
  for (double x : r.reductions) os << '\x1f' << x;
  return os.str();
}

RunRecord decode(const std::string& s) {
  std::vector<std::string> f;
  std::string item;
  std::stringstream ss(s);
  while (std::getline(ss, item, '\x1f')) f.push_back(item);
  require(f.size() >= 6, "study::decode: malformed record");
  RunRecord r;
  r.index = std::stol(f[0]);
  r.status = f[1];
  r.exitCode = std::stoi(f[2]);
  r.reason = f[3];
  r.solverSeconds = std::strtod(f[4].c_str(), nullptr);
  r.wallSeconds = std::strtod(f[5].c_str(), nullptr);
  for (std::size_t i = 6; i < f.size(); ++i) r.reductions.push_back(std::strtod(f[i].c_str(), nullptr));
  return r;
}

PreparedStudy::PreparedStudy(const StudyOptions& opt) : opt_(opt) {
  if (opt_.keep != "none" && opt_.keep != "sensors" && opt_.keep != "all")
    throw InputError("--keep " + opt_.keep + ": use none, sensors or all");
  if (opt_.outDir.empty()) throw InputError("study: --out DIR is required");
  plan_ = makePlan(opt_.vary, opt_.samples, opt_.seed);
  for (const auto& n : plan_.names)
    for (const auto& [k, v] : opt_.sets)
      if (k == n) throw InputError("parameter '" + n + "' is given both by --set and by --vary");
  // The scene with the first parameter set: parameter names, and the sensor columns
  // the reductions may use.
  Overrides first = opt_.sets;
  for (std::size_t j = 0; j < plan_.names.size(); ++j) first.emplace_back(plan_.names[j], plan_.values[0][j]);
  const Scene scene = loadScene(opt_.scene, first, allTags());
  std::vector<std::string> columns = sensorColumns(scene.model.sensors());
  if (scene.model.writesLoadFactor()) columns.insert(columns.begin(), "lambda");
  for (const std::string& r : opt_.reduce) {
    const auto eq = r.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == r.size())
      throw InputError("--reduce " + r + ": expected NAME=EXPRESSION");
    reductions_.emplace_back(r.substr(0, eq), r.substr(eq + 1), columns);
    for (const auto& n : plan_.names)
      if (n == reductions_.back().name()) throw InputError("--reduce " + r + ": '" + n + "' is also a parameter");
  }
  sceneHash_ = hashOf(readFile(opt_.scene));
  std::error_code ec;
  fs::create_directories(opt_.outDir + "/runs", ec);
  if (ec) throw InputError("--out " + opt_.outDir + ": cannot be created: " + ec.message());
  for (long i = 0; i < runs(); ++i) pending_.push_back(i);
  if (launcherRank() != 0) return;  // an MPI worker: rank 0 keeps the study's files
  if (opt_.resume) loadPrevious();
  writeStudyJson();
}

std::string PreparedStudy::runDir(long i) const { return opt_.outDir + "/runs/" + std::to_string(i); }

void PreparedStudy::writeStudyJson() const {
  std::ostringstream os;
  os << "{\n  \"scene\": " << jsonString(fs::absolute(opt_.scene).string()) << ",\n  \"scene_hash\": \"" << sceneHash_
     << "\",\n  \"command\": " << jsonString(opt_.command) << ",\n  \"runs\": " << runs() << ",\n  \"parameters\": [";
  for (std::size_t j = 0; j < plan_.names.size(); ++j) os << (j ? ", " : "") << jsonString(plan_.names[j]);
  os << "],\n  \"vary\": [";
  for (std::size_t j = 0; j < opt_.vary.size(); ++j) os << (j ? ", " : "") << jsonString(opt_.vary[j]);
  os << "],\n  \"set\": [";
  for (std::size_t j = 0; j < opt_.sets.size(); ++j)
    os << (j ? ", " : "") << jsonString(opt_.sets[j].first + "=" + opt_.sets[j].second);
  os << "],\n  \"reductions\": {";
  for (std::size_t j = 0; j < reductions_.size(); ++j)
    os << (j ? ", " : "") << jsonString(reductions_[j].name()) << ": " << jsonString(reductions_[j].text());
  os << "},\n  \"keep\": " << jsonString(opt_.keep) << "\n}\n";
  writeAtomically(opt_.outDir + "/study.json", os.str());
}

void PreparedStudy::loadPrevious() {
  const std::string json = readFile(opt_.outDir + "/study.json"), csv = opt_.outDir + "/study.csv";
  if (json.empty() || !fs::exists(csv)) return;  // nothing to resume: run everything
  const std::string oldHash = jsonValue(json, "scene_hash");
  if (oldHash != sceneHash_)
    throw InputError("--resume: " + opt_.outDir + "/study.csv belongs to another version of the scene (hash " +
                     oldHash + ", now " + sceneHash_ + "); use another --out or run without --resume");
  std::ifstream f(csv);
  std::string header, line;
  std::getline(f, header);
  std::ostringstream expected;
  expected << "run";
  for (const auto& n : plan_.names) expected << "," << csvField(n);
  expected << ",status,exit_code,reason";
  for (const auto& r : reductions_) expected << "," << csvField(r.name());
  expected << ",solver_seconds,wall_seconds";
  if (header != expected.str())
    throw InputError("--resume: study.csv has the columns '" + header + "', this study '" + expected.str() + "'");
  const std::size_t statusCol = 1 + plan_.names.size();
  while (std::getline(f, line)) {
    const auto fields = splitCsvLine(line);
    if (fields.size() <= statusCol) continue;
    const long i = std::strtol(fields[0].c_str(), nullptr, 10);
    if (i < 0 || i >= runs()) continue;
    bool same = true;  // the row must be this run of this plan
    for (std::size_t j = 0; j < plan_.names.size(); ++j) same = same && fields[1 + j] == plan_.values[i][j];
    if (!same)
      throw InputError("--resume: run " + std::to_string(i) +
                       " in study.csv has other parameter values than this study");
    if (fields[statusCol] == "completed" || fields[statusCol] == "failed") previousRows_[i] = line;
  }
  pending_.clear();
  for (long i = 0; i < runs(); ++i)
    if (!previousRows_.count(i)) pending_.push_back(i);
}

pid_t PreparedStudy::launch(long i) const {
  const std::string dir = runDir(i);
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  std::vector<std::string> args{opt_.program, "run", opt_.scene, "--out", dir, "--quiet"};
  for (const auto& [k, v] : opt_.sets) args.insert(args.end(), {"--set", k + "=" + v});
  for (std::size_t j = 0; j < plan_.names.size(); ++j)
    args.insert(args.end(), {"--set", plan_.names[j] + "=" + plan_.values[i][j]});
  const std::string log = dir + "/log.txt";
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {  // the run: single-threaded, output to its log
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    setenv("OMP_NUM_THREADS", "1", 1);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(opt_.program.c_str(), argv.data());
    std::fprintf(stderr, "cannot start %s: %s\n", opt_.program.c_str(), std::strerror(errno));
    _exit(127);
  }
  return pid;
}

RunRecord PreparedStudy::collect(long i, int status, double wallSeconds) const {
  RunRecord r;
  r.index = i;
  r.wallSeconds = wallSeconds;
  r.reductions.assign(reductions_.size(), std::numeric_limits<double>::quiet_NaN());
  const std::string dir = runDir(i);
  const std::string json = readFile(dir + "/run.json");
  r.solverSeconds = json.empty() ? 0.0 : std::strtod(jsonValue(json, "solverSeconds").c_str(), nullptr);
  if (WIFSIGNALED(status)) {
    r.status = "failed";
    r.exitCode = 128 + WTERMSIG(status);
    r.reason = std::string("the run crashed (signal ") + std::to_string(WTERMSIG(status)) + ", " +
               strsignal(WTERMSIG(status)) + ")";
  } else {
    r.exitCode = WEXITSTATUS(status);
    r.status = r.exitCode == 0 ? "completed" : r.exitCode == 130 ? "interrupted" : "failed";
    if (r.exitCode != 0) {
      r.reason = jsonValue(json, "reason");
      if (r.reason.empty()) r.reason = lastLine(readFile(dir + "/log.txt"));
      if (r.reason.empty()) r.reason = "exit " + std::to_string(r.exitCode);
    }
  }
  if (r.status == "completed") {
    try {
      const SensorTable t = readSensorsCsv(dir + "/sensors.csv");
      for (std::size_t k = 0; k < reductions_.size(); ++k) r.reductions[k] = reductions_[k].evaluate(t);
    } catch (const std::exception& e) {
      r.status = "failed";
      r.reason = std::string("reading its sensors: ") + e.what();
    }
  }
  std::error_code ec;
  if (opt_.keep == "none") {
    fs::remove_all(dir, ec);
  } else if (opt_.keep == "sensors") {
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      // The tables (sensors.csv, and modes.csv of an eigen analysis) and run.json stay.
      const bool table = n.size() > 4 && n.compare(n.size() - 4, 4, ".csv") == 0;
      if (!table && n != "run.json") fs::remove_all(e.path(), ec);
    }
  }
  return r;
}

void PreparedStudy::record(const RunRecord& r, double interval) {
  records_[r.index] = r;
  if (now() - lastWrite_ >= interval) flush();
}

void PreparedStudy::flush() {
  std::ostringstream os;
  os << "run";
  for (const auto& n : plan_.names) os << "," << csvField(n);
  os << ",status,exit_code,reason";
  for (const auto& r : reductions_) os << "," << csvField(r.name());
  os << ",solver_seconds,wall_seconds\n";
  for (long i = 0; i < runs(); ++i) {
    if (auto p = previousRows_.find(i); p != previousRows_.end()) {
      os << p->second << "\n";
      continue;
    }
    auto it = records_.find(i);
    if (it == records_.end()) continue;
    const RunRecord& r = it->second;
    os << i;
    for (const auto& v : plan_.values[i]) os << "," << csvField(v);
    os << "," << r.status << "," << r.exitCode << "," << csvField(r.reason);
    for (double x : r.reductions) os << "," << number(x);
    os << "," << number(r.solverSeconds) << "," << number(r.wallSeconds) << "\n";
  }
  writeAtomically(opt_.outDir + "/study.csv", os.str());
  lastWrite_ = now();
}

namespace {

// Local processes: keep up to `jobs` runs going; hand out the next as one finishes.
int runLocal(PreparedStudy& s, const std::atomic<bool>* stop) {
  const StudyOptions& o = s.options();
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  struct Running {
    long index;
    double start;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  const auto& pending = s.pending();
  long done = 0, failed = 0;
  bool forwarded = false;
  for (;;) {
    const bool stopping = stop && stop->load();
    while (!stopping && next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const long i = pending[next++];
      running[s.launch(i)] = {i, now()};
    }
    if (stopping && !forwarded) {  // each run finishes its step and writes a valid output
      for (const auto& [pid, r] : running) kill(pid, SIGINT);
      forwarded = true;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const RunRecord r = s.collect(it->second.index, status, now() - it->second.start);
    running.erase(it);
    s.record(r);
    ++done;
    if (r.status == "failed") ++failed;
    if (!o.quiet) std::fprintf(stderr, "study: %ld of %zu runs done (%ld failed)\r", done, pending.size(), failed);
  }
  s.flush();
  if (!o.quiet && isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
  if (!o.quiet) std::fprintf(stderr, "study: %ld runs done, %ld failed\n", done, failed);
  return (stop && stop->load()) ? 130 : 0;
}

}  // namespace

int runStudy(const StudyOptions& opt, const std::atomic<bool>* stop) {
  try {
    PreparedStudy s(opt);
    const int code = underMpi() ? runStudyMpi(s, stop) : runLocal(s, stop);
    if (!opt.quiet && launcherRank() == 0)
      std::printf("study: %s/study.csv (%ld runs)\n", opt.outDir.c_str(), s.runs());
    return code;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace slidebeam::study
