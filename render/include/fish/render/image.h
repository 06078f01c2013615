#pragma once
/// \file
/// 8-bit images: loading PNG/JPEG (stb_image), writing PNG atomically (stb_image_write), and
/// small CPU drawing helpers for plots.

#include <cstdint>
#include <string>
#include <vector>

#include "fish/sim/result.h"

namespace fish::render {

/// An 8-bit image, rows top to bottom, channels interleaved.
struct Image {
  int width = 0;                     ///< Pixels.
  int height = 0;                    ///< Pixels.
  int channels = 3;                  ///< 3 (RGB) or 4 (RGBA).
  std::vector<std::uint8_t> pixels;  ///< width * height * channels bytes.

  /// A width x height image of one colour.
  static Image Filled(int width, int height, int channels, std::uint8_t r, std::uint8_t g,
                      std::uint8_t b, std::uint8_t a = 255);
  /// Pointer to pixel (x, y).
  std::uint8_t* at(int x, int y) {
    return pixels.data() +
           (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
               static_cast<size_t>(channels);
  }
  /// Pointer to pixel (x, y).
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() +
           (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
               static_cast<size_t>(channels);
  }
};

/// An RGB image from rows stored bottom to top (OpenGL's glReadPixels order).
Image FromBottomUpRgb(const std::vector<std::uint8_t>& rgb, int width, int height);

/// Loads a PNG or JPEG (anything stb_image reads) as RGBA. The error names the file and why.
sim::Result<Image> LoadImage(const std::string& path);

/// Writes a PNG: to path + ".tmp", then renamed over path, so no torn file is ever left. The
/// error names the file.
sim::Result<bool> WritePng(const std::string& path, const Image& image);

/// Encodes a PNG into memory.
std::vector<std::uint8_t> EncodePng(const Image& image);

}  // namespace fish::render
