#include "commands/gui/frame_sink.hpp"

#include <unistd.h>

#include <cctype>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "asset_io/asset_error.hpp"
#include "asset_io/image.hpp"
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

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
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

class PngSequence final : public FrameSink {
 public:
  PngSequence(std::string out, int w, int h) : dir_(std::move(out)), w_(w), h_(h) {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (!fs::is_directory(dir_) || access(dir_.c_str(), W_OK) != 0)
      throw RenderError("cannot write frames into " + dir_.string() + ": not a writable directory");
  }
  void write(const std::vector<uint8_t>& rgb) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", index_++);
    assets::write_png(dir_ / name, w_, h_, rgb);
  }
  void close() override {}
  Kind kind() const override { return Kind::kDirectory; }
  std::string path() const override { return dir_.string(); }

 private:
  fs::path dir_;
  int w_, h_;
  int index_ = 0;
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
    command_ = "ffmpeg -loglevel error -f rawvideo -pix_fmt rgb24 -s " + std::to_string(w) + "x" + std::to_string(h) +
               " -r " + rate + " -i - -pix_fmt yuv420p -y " + shell_quote(file_.temp_path().string());
  }
  ~Mp4Pipe() override {
    if (pipe_ != nullptr) pclose(pipe_);
  }
  void write(const std::vector<uint8_t>& rgb) override {
    // ffmpeg starts with the first frame: a run that fails before it leaves no empty .mp4.
    if (pipe_ == nullptr) {
      std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg must give an error, not kill us
      pipe_ = popen(command_.c_str(), "w");
      if (pipe_ == nullptr) throw RenderError("cannot start ffmpeg to write " + out_);
    }
    if (!failed_ && std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) failed_ = true;
  }
  void close() override {
    if (pipe_ == nullptr) return;
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (failed_ || status != 0) throw RenderError("ffmpeg failed to write " + out_ + "; no file written");
    commit(file_);
  }
  Kind kind() const override { return Kind::kMp4; }
  std::string path() const override { return out_; }

 private:
  std::string out_, command_;
  PendingFile file_;  // ffmpeg writes a temporary, renamed onto out_ once ffmpeg succeeded
  FILE* pipe_ = nullptr;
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
