// ChildProcess through posix_spawnp: the child gets the argument vector as it is (no shell), the
// read end of a pipe as its stdin when asked, and the default actions of the signals this
// process ignores or handles (an ignored SIGPIPE or SIGINT would otherwise be inherited).
#include "commands/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace lahaut::cli {

namespace {

// posix_spawn's attributes and file actions, freed however the start ends.
struct SpawnSetup {
  posix_spawnattr_t attr;
  posix_spawn_file_actions_t actions;
  SpawnSetup() {
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
};

[[noreturn]] void cannot_start(const std::vector<std::string>& argv, int err) {
  throw std::runtime_error("cannot start " + (argv.empty() ? std::string("(nothing)") : argv[0]) + " (" +
                           std::strerror(err) + ")");
}

}  // namespace

std::string ExitStatus::describe() const {
  if (exited) return "exited with " + std::to_string(code);
  if (signal == 0) return "ended without a status";
  return "killed by signal " + std::to_string(signal);
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, Stdin in) {
  if (argv.empty()) cannot_start(argv, EINVAL);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  SpawnSetup setup;
  sigset_t defaults, none;
  sigemptyset(&defaults);
  for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, sig);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&setup.attr, &defaults);
  posix_spawnattr_setsigmask(&setup.attr, &none);
  posix_spawnattr_setflags(&setup.attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

  int fds[2] = {-1, -1};
  if (in == Stdin::kPipe) {
    // Close-on-exec on both ends: only the dup2'ed copy reaches the child, and no later child
    // holds the write end open (the child would never see the end of its input).
    if (::pipe2(fds, O_CLOEXEC) != 0) cannot_start(argv, errno);
    posix_spawn_file_actions_adddup2(&setup.actions, fds[0], STDIN_FILENO);
    // A dying child must show as a failed write, not kill us.
    std::signal(SIGPIPE, SIG_IGN);
  }
  const int err = posix_spawnp(&pid_, args[0], &setup.actions, &setup.attr, args.data(), environ);
  if (fds[0] >= 0) ::close(fds[0]);
  if (err != 0) {
    if (fds[1] >= 0) ::close(fds[1]);
    pid_ = -1;
    cannot_start(argv, err);
  }
  stdin_fd_ = fds[1];
  guard_ = InterruptGuard(pid_);
}

ChildProcess::~ChildProcess() {
  if (!waited_ && pid_ > 0) wait();
}

bool ChildProcess::write(const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0 && stdin_fd_ >= 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return size == 0;
}

ExitStatus ChildProcess::wait() {
  if (waited_) return status_;
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
  // Waited for without reaping first, so the pid stays the child's (and not a stranger's a
  // signal handler could kill) until it has left the interrupt table.
  siginfo_t info{};
  while (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
  }
  guard_.release();
  int status = 0;
  pid_t got;
  while ((got = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  waited_ = true;
  if (got != pid_) return status_;  // lost (SIGCHLD ignored by whoever started us): not "ok"
  status_.exited = WIFEXITED(status);
  status_.code = status_.exited ? WEXITSTATUS(status) : -1;
  status_.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return status_;
}

ExitStatus run_program(const std::vector<std::string>& argv) { return ChildProcess(argv).wait(); }

}  // namespace lahaut::cli
