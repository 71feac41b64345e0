#include "output/partial_file.h"

#include <atomic>
#include <cstring>

namespace slidebeam {
namespace {
char g_partial[4096];
std::atomic<bool> g_marked{false};
}  // namespace

void markPartialFile(const std::string& path) {
  g_marked.store(false);
  if (path.size() >= sizeof g_partial) return;
  std::memcpy(g_partial, path.c_str(), path.size() + 1);
  g_marked.store(true);
}

void clearPartialFile() { g_marked.store(false); }

const char* partialFilePath() { return g_marked.load() ? g_partial : nullptr; }

}  // namespace slidebeam
