#include "apps/stop_signal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "output/partial_file.h"

namespace slidebeam {
namespace {

// Everything the handlers touch is prepared before they may run: fixed buffers and atomic
// switches (a std::string could be reallocated under a handler).
std::atomic<bool>* g_flag = nullptr;
std::atomic<bool> g_exitNow{false};  // a signal exits at once (set-up), else sets the flag
std::atomic<bool> g_ready{false};    // the buffers hold a complete exit
std::atomic<int> g_signals{0};       // signals while solving
char g_path[4096], g_tmp[4100], g_body[4096], g_message[512];

void copy(char* dst, std::size_t n, const std::string& s) { std::snprintf(dst, n, "%s", s.c_str()); }

[[noreturn]] void exitNow() {
  if (const char* partial = partialFilePath()) ::unlink(partial);
  if (g_path[0]) {
    const int fd = ::open(g_tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      const std::size_t n = std::strlen(g_body);
      const bool ok = ::write(fd, g_body, n) == static_cast<ssize_t>(n);
      ::close(fd);
      if (ok) ::rename(g_tmp, g_path);
    }
  }
  const ssize_t w = ::write(2, g_message, std::strlen(g_message));
  (void)w;
  ::_exit(130);
}

extern "C" void onStopSignal(int) {
  if (g_exitNow.load() && g_ready.load()) exitNow();
  if (g_flag) g_flag->store(true);
  if (!g_ready.load()) return;                // between set-up and solving: the flag alone
  if (g_signals.fetch_add(1) > 0) exitNow();  // a second signal: no more waiting
  ::alarm(static_cast<unsigned>(std::ceil(stopGraceSeconds())));
}

extern "C" void onGraceOver(int) {
  if (g_ready.load()) exitNow();
}

void prepare(const std::string& runJson, const std::string& statusJson, const std::string& message) {
  g_ready.store(false);  // the buffers change: no exit while they do
  copy(g_path, sizeof g_path, runJson.size() < sizeof g_path ? runJson : "");
  copy(g_tmp, sizeof g_tmp, g_path[0] ? runJson + ".tmp" : "");
  copy(g_body, sizeof g_body, statusJson);
  copy(g_message, sizeof g_message, message);
  g_ready.store(true);
}

}  // namespace

double stopGraceSeconds() {
  static const double grace = [] {
    const char* s = std::getenv("SLIDEBEAM_STOP_GRACE");
    const double g = s ? std::strtod(s, nullptr) : 10.0;
    return std::isfinite(g) && g > 0 ? std::min(g, 3600.0) : 10.0;
  }();
  return grace;
}

void installStopSignals(std::atomic<bool>* flag) {
  g_flag = flag;
  (void)stopGraceSeconds();  // read now, never in a handler
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGALRM, onGraceOver);
}

void exitOnSignalDuringSetup(const std::string& runJson, const std::string& statusJson, const std::string& message) {
  g_exitNow.store(true);
  prepare(runJson, statusJson, message);
  // A signal that came while the buffers changed is honoured now.
  if (g_flag && g_flag->load()) exitNow();
}

void stopOnSignalWhileSolving(const std::string& runJson, const std::string& statusJson, const std::string& message) {
  g_exitNow.store(false);
  prepare(runJson, statusJson, message);
  if (g_flag && g_flag->load()) onStopSignal(SIGINT);  // a signal while the buffers changed
}

}  // namespace slidebeam
