#include "fishsim/trajectory_plot.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace fishsim {
namespace {

using fish::render::Image;
using Rgb = std::array<std::uint8_t, 3>;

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

}  // namespace

Image PlotTrajectory(const LiveSim& sim, int width, int height, const std::string& name) {
  Image im = Image::Filled(width, height, 3, 250, 250, 247);
  const double L = sim.model().body_length;
  const std::vector<fish::sim::Vec3>& path = sim.trail();
  // Plot coordinates in body lengths: X = x / L, Y = -z / L (up).
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const auto& p : path) {
    x_min = std::min(x_min, p.x() / L);
    x_max = std::max(x_max, p.x() / L);
    y_min = std::min(y_min, -p.z() / L);
    y_max = std::max(y_max, -p.z() / L);
  }
  // At least 2 body lengths each way, plus a margin of half a body length.
  const double cx = 0.5 * (x_min + x_max), cy = 0.5 * (y_min + y_max);
  const double half_w = std::max(1.0, 0.5 * (x_max - x_min)) + 0.5;
  const double half_h = std::max(1.0, 0.5 * (y_max - y_min)) + 0.5;
  const int top = width >= 1000 ? 60 : 40, margin = 24;
  const double scale =
      std::min((width - 2.0 * margin) / (2 * half_w), (height - top - margin) / (2 * half_h));
  const double ox = width / 2.0, oy = top + (height - top - margin) / 2.0;
  auto px = [&](double X) { return ox + (X - cx) * scale; };
  auto py = [&](double Y) { return oy - (Y - cy) * scale; };

  // Grid every body length (every 5 when it would be denser than 25 pixels), with labels.
  const int step = scale < 25 ? 5 : 1;
  const Rgb grid{220, 222, 226}, label{120, 120, 130};
  for (int X = static_cast<int>(std::floor(cx - half_w * 2)); X <= cx + half_w * 2; ++X) {
    if (X % step != 0 || px(X) < 30 || px(X) >= width - 30) continue;
    Line(im, px(X), top, px(X), height - 1, 0, grid);
    Text(im, static_cast<int>(px(X)) + 3, height - margin + 4, std::to_string(X), 2, label);
  }
  for (int Y = static_cast<int>(std::floor(cy - half_h * 2)); Y <= cy + half_h * 2; ++Y) {
    if (Y % step != 0 || py(Y) < top + 10 || py(Y) >= height - margin - 10) continue;
    Line(im, 0, py(Y), width - 1, py(Y), 0, grid);
    Text(im, 3, static_cast<int>(py(Y)) + 3, std::to_string(Y), 2, label);
  }
  // Path.
  const Rgb path_c{30, 90, 170}, tick_c{240, 140, 30};
  for (size_t i = 1; i < path.size(); ++i)
    Line(im, px(path[i - 1].x() / L), py(-path[i - 1].z() / L), px(path[i].x() / L),
         py(-path[i].z() / L), 1, path_c);
  // Heading ticks every simulated second: a quarter body length along the heading.
  double next_tick = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (sim.trail_time()[i] + 1e-9 < next_tick) continue;
    next_tick += 1.0;
    const double yaw = sim.trail_yaw()[i];
    const double X = path[i].x() / L, Y = -path[i].z() / L;
    // Heading yaw (left positive): forward = (cos yaw, 0, -sin yaw), so Y grows with sin yaw.
    const int thick = width >= 1000 ? 1 : 0;
    Line(im, px(X), py(Y), px(X + 0.4 * std::cos(yaw)), py(Y + 0.4 * std::sin(yaw)), thick, tick_c);
    Dot(im, static_cast<int>(px(X)), static_cast<int>(py(Y)), 1 + 2 * thick, tick_c);
  }
  // Turns: where each began (green) and ended (red).
  auto at_time = [&](double t) {
    const auto it = std::lower_bound(sim.trail_time().begin(), sim.trail_time().end(), t);
    return static_cast<size_t>(std::min<std::ptrdiff_t>(
        it - sim.trail_time().begin(), static_cast<std::ptrdiff_t>(path.size()) - 1));
  };
  for (const auto& turn : sim.controller().turns()) {
    const size_t a = at_time(turn.start_s);
    Dot(im, static_cast<int>(px(path[a].x() / L)), static_cast<int>(py(-path[a].z() / L)), 5,
        {40, 170, 60});
    if (turn.ended) {
      const size_t b = at_time(turn.end_s);
      Dot(im, static_cast<int>(px(path[b].x() / L)), static_cast<int>(py(-path[b].z() / L)), 5,
          {210, 50, 40});
    }
  }
  Dot(im, static_cast<int>(px(path.front().x() / L)), static_cast<int>(py(-path.front().z() / L)),
      4, {20, 20, 20});
  // Title and legend.
  const int text_scale = width >= 1000 ? 2 : 1;
  char title[256];
  std::snprintf(title, sizeof title,
                "%s, %.1f s: centre-of-mass path from above (body lengths; x right, fish's "
                "left up)",
                name.c_str(), sim.state().time);
  Text(im, margin, 6, title, text_scale, {30, 30, 40});
  // Legend, each entry in its own colour.
  int lx = margin;
  const int ly = 6 + 12 * text_scale;
  for (auto [entry, colour] : {std::pair<const char*, Rgb>{"path", path_c},
                               {"start", {20, 20, 20}},
                               {"heading, every 1 s", tick_c},
                               {"turn start", {40, 170, 60}},
                               {"turn end", {210, 50, 40}}}) {
    Text(im, lx, ly, entry, text_scale, colour);
    lx += (static_cast<int>(std::string(entry).size()) + 4) * 6 * text_scale;
  }
  return im;
}

}  // namespace fishsim
