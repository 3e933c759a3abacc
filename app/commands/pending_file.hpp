// PendingFile: an output file written under a hidden temporary name beside its destination
// (".STEM.partial-PID.EXT": the extension kept for tools that go by it) and renamed onto it by commit(). A run that fails midway throws before
// commit(); the destructor then removes the temporary, so no partial file is ever left under the
// destination's name (and a file already there from an earlier run stays as it was). A device
// or a pipe (--csv /dev/stdout) is written in place. A SIGINT or SIGTERM runs no destructor:
// the temporaries are entered in interrupt_cleanup.hpp's table, which the signal handler empties.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "commands/interrupt_cleanup.hpp"

namespace lahaut::cli {

class PendingFile {
 public:
  explicit PendingFile(std::filesystem::path destination);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::filesystem::path& path() const { return destination_; }
  const std::filesystem::path& temp_path() const { return temp_; }
  // Renames the temporary onto the destination. Returns "" or the reason it failed (the
  // temporary is then removed).
  std::string commit();

 private:
  std::filesystem::path destination_, temp_;
  bool direct_ = false;  // a device or pipe: written in place
  bool committed_ = false;
  InterruptGuard guard_;  // the temporary, removed by a SIGINT or SIGTERM
};

// A text output (CSV, Markdown) through a PendingFile. open() and commit() throw SceneError
// "FILE: cannot write (REASON)" (exit 2): an unwritable path or a write that failed midway
// (disk full, file too large).
class PendingStream {
 public:
  explicit PendingStream(const std::filesystem::path& destination);
  std::ofstream& out() { return out_; }
  void commit();

 private:
  PendingFile file_;
  std::ofstream out_;
};

// An output directory (compare --out DIR): created when missing, and removed again when the run
// fails before keep() and left it empty. Throws SceneError "DIR: cannot create (REASON)".
class OutputDirectory {
 public:
  explicit OutputDirectory(std::filesystem::path dir);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  void keep() {
    created_ = false;
    guard_.release();
  }

 private:
  std::filesystem::path dir_;
  bool created_ = false;
  InterruptGuard guard_;  // a directory created here, removed (when empty) by a SIGINT or SIGTERM
};

}  // namespace lahaut::cli
