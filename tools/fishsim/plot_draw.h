#pragma once
// Small CPU drawing helpers for the plots fishsim writes as PNG (the trajectory plot, the
// tuner's convergence and the sweep's figure): dots, lines and stb_easy_font text.

#include <array>
#include <cstdint>
#include <string>

#include "fish/render/image.h"

namespace fishsim {

/// An 8-bit RGB colour.
using Rgb = std::array<std::uint8_t, 3>;

/// A filled disc of `radius` pixels at (x, y), clipped to the image.
void Dot(fish::render::Image& im, int x, int y, int radius, const Rgb& c);

/// A line from (x0, y0) to (x1, y1) in pixels, `radius` pixels thick (a dot per pixel step).
void Line(fish::render::Image& im, double x0, double y0, double x1, double y1, int radius,
          const Rgb& c);

/// Text with its top left at (x, y), stb_easy_font's glyphs scaled by an integer factor.
void Text(fish::render::Image& im, int x, int y, const std::string& s, int scale, const Rgb& c);

/// The width of Text(s) at `scale`, pixels.
int TextWidth(const std::string& s, int scale);

}  // namespace fishsim
