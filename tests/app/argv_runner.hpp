// Runs the real `lahaut` binary from an argument vector (fork + execve, no shell), in a working
// directory of the test's choosing: the output names under test (quotes, `;`, `$(...)`,
// backticks) reach it exactly as written, and a command a shell would have run lands in that
// directory, where the test looks for it. start_lahaut/wait_lahaut let a test signal the run
// while it is writing (it runs in its own process group, as a terminal's foreground job does,
// so that a signal to the group reaches its children too, as Ctrl+C does).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace lahaut::test {

struct ArgvResult {
  bool exited = false;
  int exit_code = -1;  // when exited
  int signal = 0;      // when killed by a signal
  std::string out, err;
};

struct Started {
  pid_t pid = -1;
  std::filesystem::path out, err;  // where its stdout and stderr go
};

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// env: "NAME=VALUE" entries set on top of this process's environment.
inline Started start_lahaut(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                            const std::vector<std::string>& env = {}) {
  static int counter = 0;
  Started s;
  const auto tmp = std::filesystem::temp_directory_path();
  const std::string stem = "lahaut_argv_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  s.out = tmp / (stem + ".out");
  s.err = tmp / (stem + ".err");
  // Everything the child needs is made before fork: after it, only async-signal-safe calls.
  std::vector<std::string> all = {LAHAUT_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> vars;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string v(*e);
    bool replaced = false;
    for (const auto& x : env) replaced |= v.compare(0, x.find('=') + 1, x, 0, x.find('=') + 1) == 0;
    if (!replaced) vars.push_back(v);
  }
  vars.insert(vars.end(), env.begin(), env.end());
  std::vector<char*> envp;
  for (auto& v : vars) envp.push_back(v.data());
  envp.push_back(nullptr);
  const std::string out = s.out.string(), err = s.err.string(), dir = cwd.string();
  s.pid = ::fork();
  if (s.pid == 0) {
    ::setpgid(0, 0);
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0 || ::dup2(in, 0) < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0 ||
        ::chdir(dir.c_str()) != 0)
      ::_exit(126);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  if (s.pid > 0) ::setpgid(s.pid, s.pid);  // also here: no race with a signal sent right away
  return s;
}

inline ArgvResult wait_lahaut(const Started& s) {
  ArgvResult r;
  int status = 0;
  while (::waitpid(s.pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.exited = WIFEXITED(status);
  r.exit_code = r.exited ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  r.out = file_text(s.out);
  r.err = file_text(s.err);
  std::filesystem::remove(s.out);
  std::filesystem::remove(s.err);
  return r;
}

inline ArgvResult run_lahaut_argv(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                                  const std::vector<std::string>& env = {}) {
  return wait_lahaut(start_lahaut(args, cwd, env));
}

// Polls until ready() holds (true) or the time runs out (false).
inline bool wait_until(const std::function<bool()>& ready, double seconds = 60.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ready();
}

// Every path under dir (hidden ones included), relative to it.
inline std::set<std::string> tree(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    names.insert(e.path().lexically_relative(dir).string());
  return names;
}

// A temporary the pending-file mechanism left under dir, with bytes in it: a hidden
// ".NAME.partial-PID..." file, or a file inside such a hidden folder (a PNG sequence's frames).
inline bool partial_written(const std::filesystem::path& dir) {
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec) || it->file_size(ec) == 0) continue;
    for (const auto& part : it->path().lexically_relative(dir)) {
      const std::string name = part.string();
      if (name.rfind(".", 0) == 0 && name.find(".partial-") != std::string::npos) return true;
    }
  }
  return false;
}

// A fresh, empty directory for one test, under the system's temporary directory.
inline std::filesystem::path fresh_dir(const std::string& label) {
  const auto d = std::filesystem::temp_directory_path() / ("lahaut_" + label + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// File names a shell would take for commands: each, run by a shell, would create a file
// (PWNED...) in the working directory.
inline const std::vector<std::string>& hostile_names() {
  static const std::vector<std::string> names = {
      "x'; touch PWNED1; echo '",          // closes a single-quoted string
      "x\"; touch PWNED2; echo \"",        // closes a double-quoted one
      "$(touch PWNED3)",                   // command substitution
      "`touch PWNED4`",                    // the old form
      "a;touch PWNED5&&b|c>PWNED6 -d",     // separators, a pipe, a redirection, a leading dash later
  };
  return names;
}

}  // namespace lahaut::test
