#include "apps/stop_signal.h"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>

namespace slidebeam {
namespace {

// Everything the handler touches is prepared before it may run: fixed buffers and an
// atomic switch (a std::string could be reallocated under the handler).
std::atomic<bool>* g_flag = nullptr;
std::atomic<bool> g_setup{false};
char g_path[4096], g_tmp[4100], g_body[4096], g_message[512];

void copy(char* dst, std::size_t n, const std::string& s) { std::snprintf(dst, n, "%s", s.c_str()); }

extern "C" void onStopSignal(int) {
  if (!g_setup.load()) {
    if (g_flag) g_flag->store(true);
    return;
  }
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

}  // namespace

void installStopSignals(std::atomic<bool>* flag) {
  g_flag = flag;
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

void exitOnSignalDuringSetup(const std::string& runJson, const std::string& statusJson, const std::string& message) {
  g_setup.store(false);  // the buffers change: no exit while they do
  copy(g_path, sizeof g_path, runJson.size() < sizeof g_path ? runJson : "");
  copy(g_tmp, sizeof g_tmp, g_path[0] ? runJson + ".tmp" : "");
  copy(g_body, sizeof g_body, statusJson);
  copy(g_message, sizeof g_message, message);
  g_setup.store(true);
  // A signal that came while the buffers changed is honoured now.
  if (g_flag && g_flag->load()) onStopSignal(SIGINT);
}

void stopOnSignalWhileSolving() { g_setup.store(false); }

}  // namespace slidebeam
