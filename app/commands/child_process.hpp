// ChildProcess: starts a program from an argument vector (posix_spawnp: no shell ever reads the
// arguments, so a file name holding quotes, `;`, `$(...)` or backticks is passed as it is),
// optionally with a pipe to its standard input, and waits for its exit status. The one way
// `lahaut` runs another program (ffmpeg for `render --out FILE.mp4`, python for `compare`'s plot).
// While it runs, the child is known to interrupt_cleanup.hpp, so a Ctrl+C kills it before the
// files it writes are removed.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

#include "commands/interrupt_cleanup.hpp"

namespace lahaut::cli {

// How a child ended: exited with a code, or was killed by a signal.
struct ExitStatus {
  bool exited = false;
  int code = -1;   // when exited
  int signal = 0;  // when killed
  bool ok() const { return exited && code == 0; }
  std::string describe() const;  // "exited with 3", "killed by signal 9"
};

class ChildProcess {
 public:
  enum class Stdin { kInherit, kPipe };
  // argv[0] is looked up on PATH unless it holds a '/'. Throws std::runtime_error "cannot start
  // PROGRAM (REASON)" when it cannot be started (not found, not executable).
  explicit ChildProcess(const std::vector<std::string>& argv, Stdin in = Stdin::kInherit);
  ~ChildProcess();  // a child not waited for is waited for here (its stdin closed first)
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all of data to the child's stdin (kPipe only); false once the child stopped reading
  // (it exited: SIGPIPE is ignored while a pipe is open, so that shows as a failed write).
  bool write(const void* data, size_t size);
  // Closes the child's stdin, waits for it to end and returns how.
  ExitStatus wait();

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  bool waited_ = false;
  ExitStatus status_;
  InterruptGuard guard_;  // the child is killed by a Ctrl+C before the partial files go
};

// Starts argv, waits for it and returns how it ended (no pipe). Throws as ChildProcess does.
ExitStatus run_program(const std::vector<std::string>& argv);

}  // namespace lahaut::cli
