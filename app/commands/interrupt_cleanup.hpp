// InterruptGuard: what a run interrupted by SIGINT (Ctrl+C) or SIGTERM must undo before it dies.
// The outputs are written under hidden temporary names (pending_file.hpp) whose destructors
// remove them when a run fails; a signal runs no destructor, so each temporary is also entered
// here, in a fixed table the signal handler can read without allocating or locking. The handler
// kills the children still running (ffmpeg, the plot script: they could go on writing), unlinks
// the temporary files, removes the hidden frame folders and the output directories the run
// created and left empty, then raises the signal again with its default action: the process ends
// "killed by SIGINT" as it would have without the handler. A signal ignored when the process
// started (nohup, a background job) stays ignored, and a handler already in place (the
// sandbox's) is left alone.
#pragma once

#include <sys/types.h>

#include <filesystem>

namespace lahaut::cli {

class InterruptGuard {
 public:
  enum class Kind {
    kFile,              // unlinked
    kDirectoryIfEmpty,  // removed when empty (an output directory the run created)
    kDirectoryTree,     // its files unlinked, then itself removed (a hidden frame folder)
  };
  InterruptGuard() = default;  // guards nothing
  // Enters the path (relative paths are taken from the working directory, which `lahaut` never
  // changes). The table holds 64 entries of up to PATH_MAX bytes; a path beyond that is left out.
  InterruptGuard(const std::filesystem::path& path, Kind kind);
  explicit InterruptGuard(pid_t child);  // killed (SIGKILL) and reaped before any unlinking
  ~InterruptGuard() { release(); }
  InterruptGuard(InterruptGuard&& other) noexcept : slot_(other.slot_) { other.slot_ = -1; }
  InterruptGuard& operator=(InterruptGuard&& other) noexcept;
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // Forgets the entry: the file was renamed into place or removed by its owner, the child reaped.
  void release();
  bool active() const { return slot_ >= 0; }

 private:
  int slot_ = -1;
};

}  // namespace lahaut::cli
