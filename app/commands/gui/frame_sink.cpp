#include "commands/gui/frame_sink.hpp"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "asset_io/asset_error.hpp"
#include "asset_io/image.hpp"
#include "commands/child_process.hpp"
#include "commands/pending_file.hpp"
#include "render/render_error.hpp"

namespace lahaut::cli {

namespace fs = std::filesystem;
using render::RenderError;

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

// A file we are about to create: its directory must exist and be writable, and the file
// itself, if present, writable.
void check_file_writable(const std::string& out) {
  const fs::path p(out);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw RenderError("cannot write " + out + ": no directory " + dir.string());
  if (fs::is_directory(p, ec)) throw RenderError("cannot write " + out + ": it is a directory");
  if (access(dir.c_str(), W_OK) != 0 || (fs::exists(p, ec) && access(p.c_str(), W_OK) != 0))
    throw RenderError("cannot write " + out + ": permission denied");
}

// The temporary's rename onto the destination, as a RenderError when it fails.
void commit(PendingFile& file) {
  if (const std::string why = file.commit(); !why.empty())
    throw RenderError("cannot write " + file.path().string() + ": " + why);
}

class PngFile final : public FrameSink {
 public:
  PngFile(std::string out, int w, int h) : out_(std::move(out)), file_(out_), w_(w), h_(h) {
    check_file_writable(out_);
  }
  void write(const std::vector<uint8_t>& rgb) override { last_ = rgb; }
  void close() override {
    if (last_.empty()) return;
    try {
      assets::write_png(file_.temp_path(), w_, h_, last_);
    } catch (const assets::AssetError&) {
      throw RenderError("cannot write " + out_ + " (disk full or not writable); no file written");
    }
    commit(file_);
  }
  Kind kind() const override { return Kind::kPng; }
  std::string path() const override { return out_; }

 private:
  std::string out_;
  PendingFile file_;  // the PNG goes under a temporary name, renamed once whole
  int w_, h_;
  std::vector<uint8_t> last_;
};

// The frames go into a hidden folder and are moved into place by close(), so a run that fails
// midway (or is interrupted) leaves no half sequence. A target that does not exist yet gets the
// hidden folder beside it, renamed onto it at the end; an existing one gets it inside, and its
// frames are renamed out of it one by one (after checking that nothing is in their way).
class PngSequence final : public FrameSink {
 public:
  PngSequence(const std::string& out, int w, int h) : out_(out), dir_(without_trailing_slash(out)), w_(w), h_(h) {
    std::error_code ec;
    if (fs::exists(dir_, ec)) {
      if (!fs::is_directory(dir_, ec) || access(dir_.c_str(), W_OK) != 0) unwritable();
      existed_ = true;
      hidden_ = dir_ / hidden_name(".frames");
    } else {
      const fs::path parent = dir_.has_parent_path() ? dir_.parent_path() : fs::path(".");
      if (!fs::is_directory(parent, ec)) {
        try {
          parent_.emplace(parent);  // created, and removed again if the run leaves it empty
        } catch (const std::exception&) {
          unwritable();
        }
      }
      if (access(parent.c_str(), W_OK) != 0) unwritable();
      std::string stem = ".";  // appended: g++ 12 warns (-Wrestrict) on literal + rvalue
      stem += dir_.filename().string();
      hidden_ = parent / hidden_name(stem);
    }
    guard_ = InterruptGuard(hidden_, InterruptGuard::Kind::kDirectoryTree);
    if (!fs::create_directory(hidden_, ec)) unwritable();
  }
  ~PngSequence() override {
    std::error_code ec;
    if (!hidden_.empty()) fs::remove_all(hidden_, ec);  // nothing there once close() succeeded
  }
  void write(const std::vector<uint8_t>& rgb) override {
    try {
      assets::write_png(hidden_ / frame_name(index_), w_, h_, rgb);
    } catch (const assets::AssetError&) {
      throw RenderError("cannot write frame " + std::to_string(index_) + " into " + dir_.string() +
                        " (disk full or not writable); no frames written");
    }
    ++index_;
  }
  void close() override {
    std::error_code ec;
    if (!existed_) {
      fs::rename(hidden_, dir_, ec);
      if (ec) throw RenderError("cannot write frames into " + dir_.string() + ": " + ec.message() + "; no frames written");
      if (parent_) parent_->keep();
    } else {
      for (int i = 0; i < index_; ++i)
        if (fs::is_directory(dir_ / frame_name(i), ec))
          throw RenderError("cannot write " + (dir_ / frame_name(i)).string() + ": it is a directory; no frames written");
      for (int i = 0; i < index_; ++i) {
        fs::rename(hidden_ / frame_name(i), dir_ / frame_name(i), ec);
        if (ec) throw RenderError("cannot write " + (dir_ / frame_name(i)).string() + ": " + ec.message());
      }
      fs::remove(hidden_, ec);
    }
    hidden_.clear();
    guard_.release();
  }
  Kind kind() const override { return Kind::kDirectory; }
  std::string path() const override { return out_; }

 private:
  static std::string frame_name(int i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    return name;
  }
  static fs::path without_trailing_slash(std::string out) {
    while (out.size() > 1 && out.back() == '/') out.pop_back();
    return out;
  }
  static std::string hidden_name(const std::string& stem) { return stem + ".partial-" + std::to_string(::getpid()); }
  [[noreturn]] void unwritable() const {
    throw RenderError("cannot write frames into " + dir_.string() + ": not a writable directory");
  }

  std::string out_;  // as the user wrote it ("frames/"), for the report
  fs::path dir_, hidden_;
  int w_, h_;
  int index_ = 0;
  bool existed_ = false;
  std::optional<OutputDirectory> parent_;  // a missing parent, created for the sequence
  InterruptGuard guard_;                   // the hidden folder, removed by a SIGINT or SIGTERM
};

class Mp4Pipe final : public FrameSink {
 public:
  Mp4Pipe(std::string out, int w, int h, double fps) : out_(std::move(out)), file_(out_) {
    if (find_on_path("ffmpeg").empty())
      throw RenderError("ffmpeg not found on PATH: cannot write " + out_ +
                        " (install ffmpeg, or use --out DIR/ for PNG frames)");
    if (w % 2 != 0 || h % 2 != 0)
      throw RenderError("cannot write " + out_ + ": an .mp4 (yuv420p) needs an even width and height, got " +
                        std::to_string(w) + "x" + std::to_string(h));
    check_file_writable(out_);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", fps);
    // "file:" makes ffmpeg take the name as a file whatever it holds (a ':' would otherwise
    // name a protocol); the arguments reach it as they are, through no shell.
    argv_ = {"ffmpeg", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
             "-s", std::to_string(w) + "x" + std::to_string(h), "-r", rate, "-i", "-",
             "-pix_fmt", "yuv420p", "-y", "file:" + file_.temp_path().string()};
  }
  void write(const std::vector<uint8_t>& rgb) override {
    // ffmpeg starts with the first frame: a run that fails before it leaves no empty .mp4.
    if (!ffmpeg_) {
      try {
        ffmpeg_.emplace(argv_, ChildProcess::Stdin::kPipe);
      } catch (const std::exception& e) {
        throw RenderError(std::string(e.what()) + " to write " + out_);
      }
    }
    if (!failed_ && !ffmpeg_->write(rgb.data(), rgb.size())) failed_ = true;
  }
  void close() override {
    if (!ffmpeg_) return;
    const ExitStatus status = ffmpeg_->wait();
    if (failed_ || !status.ok()) throw RenderError("ffmpeg failed to write " + out_ + "; no file written");
    commit(file_);
  }
  Kind kind() const override { return Kind::kMp4; }
  std::string path() const override { return out_; }

 private:
  std::string out_;
  std::vector<std::string> argv_;
  PendingFile file_;  // ffmpeg writes a temporary, renamed onto out_ once ffmpeg succeeded
  std::optional<ChildProcess> ffmpeg_;  // declared after file_: waited for before the temporary goes
  bool failed_ = false;
};

}  // namespace

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::string all(path);
  size_t start = 0;
  while (start <= all.size()) {
    const size_t end = all.find(':', start);
    const std::string dir = all.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return dir.empty() ? "." : dir;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

FrameSink::Kind FrameSink::kind_of(const std::string& out) {
  if (ends_with(out, ".mp4")) return Kind::kMp4;
  if (ends_with(out, ".png")) return Kind::kPng;
  std::error_code ec;
  if (!out.empty() && (out.back() == '/' || fs::is_directory(out, ec))) return Kind::kDirectory;
  throw RenderError("--out " + out + ": expected FILE.png, a directory (DIR/ or an existing one) or FILE.mp4");
}

std::unique_ptr<FrameSink> FrameSink::open(const std::string& out, int width, int height, double fps) {
  switch (kind_of(out)) {
    case Kind::kMp4: return std::make_unique<Mp4Pipe>(out, width, height, fps);
    case Kind::kPng: return std::make_unique<PngFile>(out, width, height);
    default: return std::make_unique<PngSequence>(out, width, height);
  }
}

}  // namespace lahaut::cli
