// FrameSink: where `lahaut render` puts its frames: one PNG (the last frame), a numbered PNG
// sequence in a directory, or an .mp4 encoded by an ffmpeg child reading raw RGB on stdin.
// open() checks the destination before any simulation time is spent.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lahaut::cli {

class FrameSink {
 public:
  enum class Kind { kPng, kDirectory, kMp4 };
  virtual ~FrameSink() = default;
  // Throws render::RenderError with a one-line reason (bad extension, unwritable, no ffmpeg).
  static std::unique_ptr<FrameSink> open(const std::string& out, int width, int height, double fps);
  static Kind kind_of(const std::string& out);  // throws for a path that is none of the three

  virtual void write(const std::vector<uint8_t>& rgb) = 0;  // one frame, rows top down
  virtual void close() = 0;                                 // flush; throws if the output failed
  virtual Kind kind() const = 0;
  virtual std::string path() const = 0;  // what was written (file, or directory)
};

// The directory containing an executable of this name on $PATH, or "" when there is none.
std::string find_on_path(const std::string& program);

}  // namespace lahaut::cli
