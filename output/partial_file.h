// The file a writer is writing now, for a signal handler that ends the process inside a
// step (apps/stop_signal.h): it removes that file, so that no torn frame or index lies
// beside the complete ones.
#pragma once
#include <string>

namespace slidebeam {

/// Marks `path` as being written, until clearPartialFile(). Paths longer than 4 KiB are
/// not marked.
void markPartialFile(const std::string& path);
void clearPartialFile();
/// The marked path, or nullptr; async-signal-safe (a fixed buffer behind an atomic switch).
const char* partialFilePath();

/// Marks a path for the lifetime of the object.
class PartialFileMark {
 public:
  explicit PartialFileMark(const std::string& path) { markPartialFile(path); }
  ~PartialFileMark() { clearPartialFile(); }
  PartialFileMark(const PartialFileMark&) = delete;
  PartialFileMark& operator=(const PartialFileMark&) = delete;
};

}  // namespace slidebeam
