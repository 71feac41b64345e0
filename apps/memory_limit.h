// The command line's guard against a model larger than the machine (docs/robustness.md).
// Linux overcommits: an allocation beyond the physical memory succeeds, and the kernel's
// OOM killer later ends the process with SIGKILL, with no message and run.json left at
// "running". With the address space limited to the memory the process could ever use,
// such an allocation fails at once (std::bad_alloc) and the run ends as a failure,
// "out of memory", exit 1 (kOtherError), with run.json saying so.
#pragma once
#include <cstdint>

namespace slidebeam {

/// Bytes the process can use at most: physical memory plus swap, or the cgroup's
/// memory.max (a container's limit) when smaller; 0 when unknown.
std::uint64_t usableMemoryBytes();

/// Lowers the soft RLIMIT_AS to usableMemoryBytes() plus room for what is only reserved
/// (mapped libraries, thread stacks, malloc arenas). Never raises a limit the user set;
/// does nothing under AddressSanitizer, whose shadow memory is reserved address space.
void limitAddressSpaceToMemory();

}  // namespace slidebeam
