#include "fish/render/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace fish::render {

Image Image::Filled(int width, int height, int channels, std::uint8_t r, std::uint8_t g,
                    std::uint8_t b, std::uint8_t a) {
  Image im;
  im.width = width;
  im.height = height;
  im.channels = channels;
  im.pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(height) *
                   static_cast<size_t>(channels));
  const std::uint8_t c[4] = {r, g, b, a};
  for (size_t i = 0; i < im.pixels.size(); ++i) im.pixels[i] = c[i % static_cast<size_t>(channels)];
  return im;
}

Image FromBottomUpRgb(const std::vector<std::uint8_t>& rgb, int width, int height) {
  Image im;
  im.width = width;
  im.height = height;
  im.channels = 3;
  im.pixels.resize(rgb.size());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::copy_n(
        rgb.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(height - 1 - y) * row), row,
        im.pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(y) * row));
  return im;
}

sim::Result<Image> LoadImage(const std::string& path) {
  int w = 0, h = 0, n = 0;
  std::uint8_t* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (data == nullptr) {
    const char* why = std::filesystem::exists(path) ? stbi_failure_reason() : "no such file";
    return sim::Error{path + ": cannot read the image (" + std::string(why ? why : "unknown") +
                      "); PNG and JPEG are supported"};
  }
  Image im;
  im.width = w;
  im.height = h;
  im.channels = 4;
  im.pixels.assign(data, data + static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  stbi_image_free(data);
  return im;
}

std::vector<std::uint8_t> EncodePng(const Image& image) {
  std::vector<std::uint8_t> out;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        auto* v = static_cast<std::vector<std::uint8_t>*>(ctx);
        const auto* p = static_cast<const std::uint8_t*>(data);
        v->insert(v->end(), p, p + size);
      },
      &out, image.width, image.height, image.channels, image.pixels.data(),
      image.width * image.channels);
  return out;
}

sim::Result<bool> WritePng(const std::string& path, const Image& image) {
  const std::vector<std::uint8_t> png = EncodePng(image);
  if (png.empty()) return sim::Error{path + ": cannot encode the PNG"};
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) return sim::Error{path + ": cannot write (" + std::strerror(errno) + ")"};
  const bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
  const bool closed = std::fclose(f) == 0;
  std::error_code ec;
  if (!ok || !closed) {
    std::filesystem::remove(tmp, ec);
    return sim::Error{path + ": cannot write (disk full?)"};
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return sim::Error{path + ": cannot write (" + ec.message() + ")"};
  }
  return true;
}

}  // namespace fish::render
