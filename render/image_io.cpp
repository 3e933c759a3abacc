#include "render/image_io.hpp"

#include <cstdio>

#include <stb_image_write.h>

#include "render/render_error.hpp"

namespace lahaut::render {

namespace {

struct PngOut {
  std::FILE* file;
  bool failed = false;
};

}  // namespace

void write_png(const std::filesystem::path& file, int width, int height, const std::vector<uint8_t>& rgb) {
  if (rgb.size() < static_cast<size_t>(width) * height * 3) throw RenderError("cannot write " + file.string() + ": short image");
  stbi_flip_vertically_on_write(0);  // read_rgb already turned GL's bottom-up rows top-down
  // Through our own FILE, not stbi_write_png: that one ignores fwrite's result, so a full disk
  // or the file size limit would leave a cut PNG that reports success.
  PngOut out{std::fopen(file.c_str(), "wb")};
  if (out.file == nullptr) throw RenderError("cannot write " + file.string());
  const auto put = [](void* context, void* data, int size) {
    auto* o = static_cast<PngOut*>(context);
    if (!o->failed && std::fwrite(data, 1, static_cast<size_t>(size), o->file) != static_cast<size_t>(size))
      o->failed = true;
  };
  const bool encoded = stbi_write_png_to_func(put, &out, width, height, 3, rgb.data(), width * 3) != 0;
  const bool closed = std::fclose(out.file) == 0;
  if (!encoded || out.failed || !closed) throw RenderError("cannot write " + file.string());
}

}  // namespace lahaut::render
