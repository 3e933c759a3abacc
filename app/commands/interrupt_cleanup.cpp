// The table of interrupt_cleanup.hpp and its signal handler. Everything the handler calls is
// async-signal-safe (kill, waitpid, open, getdents64, unlinkat, unlink, rmdir, sigaction,
// sigprocmask, raise): it allocates nothing and takes no lock; the table's entries are published
// with an atomic state, so an entry is read only once its path is whole.
#include "commands/interrupt_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace lahaut::cli {

namespace {

constexpr int kSlots = 64;
constexpr int kFree = 0, kFilling = 1, kLive = 2;
constexpr int kChild = -1;  // Slot::kind of a child process
constexpr int kSignals[] = {SIGINT, SIGTERM};

struct Slot {
  std::atomic<int> state{kFree};
  int kind = 0;
  pid_t pid = -1;
  char path[PATH_MAX] = {};
};

Slot g_slots[kSlots];
std::atomic<bool> g_installed{false};

bool live(const Slot& s) { return s.state.load(std::memory_order_acquire) == kLive; }

// The files of a folder (one level: a frame folder has no subfolders), then the folder.
void remove_tree(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    // Entries unlinked while the directory is read may shift it: read it again until a pass
    // finds nothing left to unlink.
    for (bool removed = true; removed;) {
      removed = false;
      ::lseek(fd, 0, SEEK_SET);
      alignas(dirent64) char buf[4096];
      for (ssize_t n; (n = ::getdents64(fd, buf, sizeof buf)) > 0;) {
        for (ssize_t at = 0; at < n;) {
          const auto* d = reinterpret_cast<const dirent64*>(buf + at);
          at += d->d_reclen;
          if (std::strcmp(d->d_name, ".") == 0 || std::strcmp(d->d_name, "..") == 0) continue;
          if (::unlinkat(fd, d->d_name, 0) == 0) removed = true;
        }
      }
    }
    ::close(fd);
  }
  ::rmdir(path);
}

void on_signal(int sig) {
  const int saved_errno = errno;
  // Children first: a running ffmpeg or plot script could otherwise create or refill a file
  // after it was unlinked.
  for (Slot& s : g_slots)
    if (live(s) && s.kind == kChild) {
      ::kill(s.pid, SIGKILL);
      ::waitpid(s.pid, nullptr, 0);
    }
  // Files and frame folders, then the directories they were in.
  for (Slot& s : g_slots) {
    if (!live(s)) continue;
    if (s.kind == static_cast<int>(InterruptGuard::Kind::kFile)) ::unlink(s.path);
    if (s.kind == static_cast<int>(InterruptGuard::Kind::kDirectoryTree)) remove_tree(s.path);
  }
  for (Slot& s : g_slots)
    if (live(s) && s.kind == static_cast<int>(InterruptGuard::Kind::kDirectoryIfEmpty)) ::rmdir(s.path);
  // Die of the same signal, with its default action, so the parent sees what killed us.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(sig);
  errno = saved_errno;  // reached only if the signal did not end the process
}

// Installed with the first entry, so commands that write nothing keep the default actions.
void install_once() {
  if (g_installed.exchange(true)) return;
  for (int sig : kSignals) {
    struct sigaction old {};
    // Ignored (nohup) stays ignored; a handler of the sandbox's own stays too.
    if (::sigaction(sig, nullptr, &old) != 0 || (old.sa_flags & SA_SIGINFO) != 0 || old.sa_handler != SIG_DFL)
      continue;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int other : kSignals) sigaddset(&sa.sa_mask, other);  // one cleanup at a time
    ::sigaction(sig, &sa, nullptr);
  }
}

int claim(int kind, pid_t pid, const char* path) {
  const size_t len = path ? std::strlen(path) : 0;
  if (len >= PATH_MAX) return -1;
  install_once();
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acquire)) continue;
    Slot& s = g_slots[i];
    s.kind = kind;
    s.pid = pid;
    if (path) std::memcpy(s.path, path, len + 1);
    s.state.store(kLive, std::memory_order_release);
    return i;
  }
  return -1;
}

}  // namespace

InterruptGuard::InterruptGuard(const std::filesystem::path& path, Kind kind)
    : slot_(claim(static_cast<int>(kind), -1, path.c_str())) {}

InterruptGuard::InterruptGuard(pid_t child) : slot_(claim(kChild, child, nullptr)) {}

InterruptGuard& InterruptGuard::operator=(InterruptGuard&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

void InterruptGuard::release() {
  if (slot_ < 0) return;
  g_slots[slot_].state.store(kFree, std::memory_order_release);
  slot_ = -1;
}

}  // namespace lahaut::cli
