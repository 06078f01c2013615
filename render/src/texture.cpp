#include "fish/render/texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace fish::render {
namespace {

using Rgb = std::array<double, 3>;

Rgb Mix(const Rgb& a, const Rgb& b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

double Smooth(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// A repeatable hash in [0, 1) of an integer cell.
double Hash(int x, int y) {
  std::uint32_t h =
      static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return static_cast<double>(h ^ (h >> 16)) / 4294967296.0;
}

// Marks (with value) the pixels whose centres a uv triangle covers.
void Fill(std::vector<std::uint8_t>& mask, int w, int h, const float* a, const float* b,
          const float* c, std::uint8_t value) {
  const double ax = double{a[0]} * w, ay = double{a[1]} * h, bx = double{b[0]} * w,
               by = double{b[1]} * h, cx = double{c[0]} * w, cy = double{c[1]} * h;
  const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  if (std::abs(area) < 1e-12) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({ax, bx, cx}))));
  const int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({ax, bx, cx}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({ay, by, cy}))));
  const int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({ay, by, cy}))));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double w0 = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / area;
      const double w1 = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) / area;
      const double w2 = 1 - w0 - w1;
      const double e = -1e-3;  // a hair of overlap closes seams between triangles
      std::uint8_t& m = mask[static_cast<size_t>(y * w + x)];
      if (w0 >= e && w1 >= e && w2 >= e && (value == 1 || m == 0)) m = value;
    }
}

}  // namespace

Image GenerateFishTexture(const SkinMesh& mesh, int width, int height) {
  const int w = width, h = height;
  // Masks in texture space: 1 = body, 2 = fin where no body is behind it (caudal, dorsal, anal;
  // the pectorals lie over the flank in a side view and get the renderer's fin tint instead).
  std::vector<std::uint8_t> mask(static_cast<size_t>(w * h), 0);
  for (int pass = 0; pass < 2; ++pass)
    for (const SkinMesh::Range& r : mesh.ranges) {
      const bool body = r.kind == PatchKind::kBody;
      if ((pass == 0) != body) continue;  // body first, fins drawn over
      for (int k = r.first_index; k < r.first_index + r.num_indices; k += 3) {
        const float* uv[3];
        for (int c = 0; c < 3; ++c)
          uv[c] = &mesh.uvs[2 * static_cast<size_t>(mesh.indices[static_cast<size_t>(k + c)])];
        Fill(mask, w, h, uv[0], uv[1], uv[2], body ? 1 : 2);
      }
    }
  // The body's silhouette per column: its top and bottom rows.
  std::vector<int> top(static_cast<size_t>(w), -1), bottom(static_cast<size_t>(w), -1);
  int first_col = w, last_col = -1;
  for (int x = 0; x < w; ++x)
    for (int y = 0; y < h; ++y)
      if (mask[static_cast<size_t>(y * w + x)] == 1) {
        if (top[static_cast<size_t>(x)] < 0) top[static_cast<size_t>(x)] = y;
        bottom[static_cast<size_t>(x)] = y;
        first_col = std::min(first_col, x);
        last_col = std::max(last_col, x);
      }
  const double body_cols = std::max(1, last_col - first_col);

  const Rgb back{0.16, 0.26, 0.30}, flank{0.62, 0.68, 0.70}, belly{0.94, 0.93, 0.88};
  const Rgb spot{0.08, 0.12, 0.14}, fin{0.90, 0.52, 0.24}, fin_edge{0.55, 0.25, 0.12};
  Image im = Image::Filled(w, h, 4, 0, 0, 0, 255);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t m = mask[static_cast<size_t>(y * w + x)];
      Rgb c = back;
      const int tx = top[static_cast<size_t>(x)], bx = bottom[static_cast<size_t>(x)];
      if (m == 1 && tx >= 0 && bx > tx) {
        const double q = (y - tx) / static_cast<double>(bx - tx);  // 0 back .. 1 belly
        const double s = (x - first_col) / body_cols;              // 0 nose .. 1 tail
        c = Mix(Mix(back, flank, Smooth(0.15, 0.5, q)), belly, Smooth(0.55, 0.85, q));
        // Dark spots on the upper flank and back, on a jittered grid.
        const double cell = 0.035;
        const int gx = static_cast<int>(std::floor(s / cell)),
                  gy = static_cast<int>(std::floor(q / 0.12));
        const double jx = (gx + 0.2 + 0.6 * Hash(gx, gy)) * cell,
                     jy = (gy + 0.2 + 0.6 * Hash(gy, gx + 7)) * 0.12;
        const double d = std::hypot((s - jx) / cell, (q - jy) / 0.12);
        if (q < 0.36 && s > 0.2 && Hash(gx + 3, gy) > 0.35)
          c = Mix(c, spot, 0.75 * (1 - Smooth(0.25, 0.4, d)));
        // Lateral line, gill arc, eye.
        const double line = 0.40 + 0.05 * s;
        c = Mix(c, spot,
                0.5 * (1 - Smooth(0.0, 0.012, std::abs(q - line))) * Smooth(0.15, 0.25, s));
        const double gill = std::abs(std::hypot((s - 0.02) * 2.2, (q - 0.5) * 0.9) - 0.40);
        if (q > 0.15 && q < 0.85) c = Mix(c, back, 0.6 * (1 - Smooth(0.0, 0.012, gill)));
        const double eye = std::hypot((s - 0.07) * body_cols, (q - 0.36) * (bx - tx));
        const double r_eye = 0.018 * body_cols;
        if (eye < r_eye)
          c = Mix(Rgb{0.85, 0.7, 0.25}, Rgb{0.02, 0.02, 0.02}, Smooth(0.45, 0.6, eye / r_eye));
      } else if (m == 2) {
        // Darker toward the fin's edge (away from the body's midline row).
        const double mid = 0.5 * h;
        c = Mix(fin, fin_edge, 0.6 * std::abs(y - mid) / mid);
      }
      std::uint8_t* p = im.at(x, y);
      for (int k = 0; k < 3; ++k)
        p[k] = static_cast<std::uint8_t>(
            std::lround(255 * std::clamp(c[static_cast<size_t>(k)], 0.0, 1.0)));
    }
  return im;
}

}  // namespace fish::render
