#include "apps/memory_limit.h"

#include <sys/resource.h>
#include <sys/sysinfo.h>

#include <algorithm>
#include <fstream>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define SLIDEBEAM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SLIDEBEAM_ASAN 1
#endif
#endif

namespace slidebeam {

std::uint64_t usableMemoryBytes() {
  struct sysinfo si {};
  if (sysinfo(&si) != 0) return 0;
  std::uint64_t bytes = (static_cast<std::uint64_t>(si.totalram) + si.totalswap) * si.mem_unit;
  // cgroup v2: "max" or a number of bytes.
  std::ifstream f("/sys/fs/cgroup/memory.max");
  std::string v;
  if (f >> v && v != "max") {
    try {
      bytes = std::min<std::uint64_t>(bytes, std::stoull(v));
    } catch (const std::exception&) {
    }
  }
  return bytes;
}

void limitAddressSpaceToMemory() {
#ifndef SLIDEBEAM_ASAN
  const std::uint64_t usable = usableMemoryBytes();
  if (usable == 0) return;
  // Reserved, not used: the mapped libraries (VTK's are large), a stack per thread and
  // glibc's malloc arenas (64 MiB of address space each).
  const std::uint64_t reserved = std::uint64_t{2} << 30;
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) != 0) return;
  const rlim_t want = static_cast<rlim_t>(usable + reserved);
  if (r.rlim_cur != RLIM_INFINITY && r.rlim_cur <= want) return;  // the user's own is lower
  r.rlim_cur = r.rlim_max == RLIM_INFINITY ? want : std::min(want, r.rlim_max);
  setrlimit(RLIMIT_AS, &r);
#endif
}

}  // namespace slidebeam
