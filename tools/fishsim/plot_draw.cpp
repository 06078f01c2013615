#include "fishsim/plot_draw.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>

namespace fishsim {

using fish::render::Image;

void Dot(Image& im, int x, int y, int radius, const Rgb& c) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = x + dx, py = y + dy;
      if (dx * dx + dy * dy > radius * radius || px < 0 || py < 0 || px >= im.width ||
          py >= im.height)
        continue;
      std::copy(c.begin(), c.end(), im.at(px, py));
    }
}

void Line(Image& im, double x0, double y0, double x1, double y1, int radius, const Rgb& c) {
  const int n =
      std::max(1, static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    Dot(im, static_cast<int>(std::lround(x0 + (x1 - x0) * t)),
        static_cast<int>(std::lround(y0 + (y1 - y0) * t)), radius, c);
  }
}

// Text with stb_easy_font (axis-aligned quads), scaled by an integer factor.
void Text(Image& im, int x, int y, const std::string& s, int scale, const Rgb& c) {
  static char buffer[60000];
  std::string copy = s;
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer, sizeof buffer);
  for (int q = 0; q < quads; ++q) {
    const auto* v = reinterpret_cast<const float*>(buffer + q * 64);  // 4 vertices of 16 bytes
    const int x0 = x + static_cast<int>(v[0] * static_cast<float>(scale)),
              y0 = y + static_cast<int>(v[1] * static_cast<float>(scale));
    const int x1 = x + static_cast<int>(v[8] * static_cast<float>(scale)),
              y1 = y + static_cast<int>(v[9] * static_cast<float>(scale));
    for (int py = std::max(0, y0); py < std::min(im.height, y1); ++py)
      for (int px = std::max(0, x0); px < std::min(im.width, x1); ++px)
        std::copy(c.begin(), c.end(), im.at(px, py));
  }
}

int TextWidth(const std::string& s, int scale) {
  std::string copy = s;
  return stb_easy_font_width(copy.data()) * scale;
}

}  // namespace fishsim
