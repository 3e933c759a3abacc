#include "commands/pending_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "physics/scene_error.hpp"

namespace lahaut::cli {

namespace fs = std::filesystem;

namespace {

fs::path temp_beside(const fs::path& destination) {
  std::string name = ".";  // appended, not "." + ...: g++ 12 warns (-Wrestrict) on literal + rvalue
  name += destination.stem().string();
  name += ".partial-" + std::to_string(::getpid());
  name += destination.extension().string();
  return destination.has_parent_path() ? destination.parent_path() / name : fs::path(name);
}

std::string reason(int err, const char* fallback) { return err != 0 ? std::strerror(err) : fallback; }

// Why writes to a file fail: the stream that failed earlier kept no errno, so one byte more is
// tried (a full disk or the file size limit refuse it again, and say so).
std::string write_failure(const fs::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "ab");
  if (f == nullptr) return reason(errno, "write failed");
  errno = 0;
  const bool refused = std::fputc('\n', f) == EOF || std::fflush(f) != 0;
  const int err = errno;
  std::fclose(f);
  return refused ? reason(err, "write failed") : "write failed";
}

}  // namespace

PendingFile::PendingFile(fs::path destination) : destination_(std::move(destination)) {
  // A device or a pipe (/dev/stdout, a FIFO) is written as it is: it cannot be renamed onto.
  std::error_code ec;
  const fs::file_status st = fs::status(destination_, ec);
  direct_ = fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st);
  temp_ = direct_ ? destination_ : temp_beside(destination_);
  if (!direct_) guard_ = InterruptGuard(temp_, InterruptGuard::Kind::kFile);
}

PendingFile::~PendingFile() {
  if (committed_ || direct_) return;
  std::error_code ec;
  fs::remove(temp_, ec);
}

std::string PendingFile::commit() {
  if (direct_) return "";
  std::error_code ec;
  if (fs::is_directory(destination_, ec)) {
    fs::remove(temp_, ec);
    return "it is a directory";
  }
  fs::rename(temp_, destination_, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(temp_, ec);
    return why;
  }
  committed_ = true;
  guard_.release();  // after the rename: until then a signal must still remove the temporary
  return "";
}

PendingStream::PendingStream(const fs::path& destination) : file_(destination) {
  std::error_code ec;
  if (fs::is_directory(destination, ec))
    throw SceneError(destination.string() + ": cannot write (it is a directory)");
  errno = 0;
  out_.open(file_.temp_path(), std::ios::binary);
  if (!out_) throw SceneError(destination.string() + ": cannot write (" + reason(errno, "cannot create it") + ")");
}

void PendingStream::commit() {
  out_.close();
  if (out_.fail())
    throw SceneError(file_.path().string() + ": cannot write (" + write_failure(file_.temp_path()) +
                     "); no file written");
  if (const std::string why = file_.commit(); !why.empty())
    throw SceneError(file_.path().string() + ": cannot write (" + why + ")");
}

OutputDirectory::OutputDirectory(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (fs::is_directory(dir_, ec)) return;
  if (fs::exists(dir_, ec)) throw SceneError(dir_.string() + ": cannot create the output directory (a file is there)");
  guard_ = InterruptGuard(dir_, InterruptGuard::Kind::kDirectoryIfEmpty);  // before it exists
  created_ = fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_, ec))
    throw SceneError(dir_.string() + ": cannot create the output directory (" + ec.message() + ")");
}

OutputDirectory::~OutputDirectory() {
  std::error_code ec;
  if (created_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

}  // namespace lahaut::cli
