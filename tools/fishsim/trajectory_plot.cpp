#include "fishsim/trajectory_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "fishsim/plot_draw.h"

namespace fishsim {
namespace {

using fish::render::Image;

const Rgb kPath{30, 90, 170}, kTick{240, 140, 30}, kStart{20, 20, 20};
const Rgb kTurnStart{40, 170, 60}, kTurnEnd{210, 50, 40};
// The other fish's paths: pale, distinct from fish 0's marks.
const std::array<Rgb, 6> kOthers{Rgb{120, 160, 215}, Rgb{140, 195, 150}, Rgb{205, 160, 205},
                                 Rgb{200, 175, 120}, Rgb{125, 195, 200}, Rgb{215, 150, 150}};

// Plot coordinates (body lengths: X = x / L, Y = -z / L, up) to pixels, framing every path.
struct PlotFrame {
  double L = 1, cx = 0, cy = 0, half_w = 1, half_h = 1, scale = 1, ox = 0, oy = 0;
  int top = 40, margin = 24;
  double Px(double X) const { return ox + (X - cx) * scale; }
  double Py(double Y) const { return oy - (Y - cy) * scale; }
  double Px(const fish::sim::Vec3& p) const { return Px(p.x() / L); }
  double Py(const fish::sim::Vec3& p) const { return Py(-p.z() / L); }
};

PlotFrame FramePaths(const Trails& trails, double L, int width, int height) {
  PlotFrame f;
  f.L = L;
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (int i = 0; i < trails.fish(); ++i)
    for (const auto& p : trails.points(i)) {
      x_min = std::min(x_min, p.x() / L);
      x_max = std::max(x_max, p.x() / L);
      y_min = std::min(y_min, -p.z() / L);
      y_max = std::max(y_max, -p.z() / L);
    }
  // At least 2 body lengths each way, plus a margin of half a body length.
  f.cx = 0.5 * (x_min + x_max);
  f.cy = 0.5 * (y_min + y_max);
  f.half_w = std::max(1.0, 0.5 * (x_max - x_min)) + 0.5;
  f.half_h = std::max(1.0, 0.5 * (y_max - y_min)) + 0.5;
  f.top = width >= 1000 ? 60 : 40;
  f.scale = std::min((width - 2.0 * f.margin) / (2 * f.half_w),
                     (height - f.top - f.margin) / (2 * f.half_h));
  f.ox = width / 2.0;
  f.oy = f.top + (height - f.top - f.margin) / 2.0;
  return f;
}

// Grid every body length (every 5 when it would be denser than 25 pixels), with labels.
void DrawGrid(Image& im, const PlotFrame& f) {
  const int step = f.scale < 25 ? 5 : 1;
  const Rgb grid{220, 222, 226}, label{120, 120, 130};
  for (int X = static_cast<int>(std::floor(f.cx - f.half_w * 2)); X <= f.cx + f.half_w * 2; ++X) {
    if (X % step != 0 || f.Px(X) < 30 || f.Px(X) >= im.width - 30) continue;
    Line(im, f.Px(X), f.top, f.Px(X), im.height - 1, 0, grid);
    Text(im, static_cast<int>(f.Px(X)) + 3, im.height - f.margin + 4, std::to_string(X), 2, label);
  }
  for (int Y = static_cast<int>(std::floor(f.cy - f.half_h * 2)); Y <= f.cy + f.half_h * 2; ++Y) {
    if (Y % step != 0 || f.Py(Y) < f.top + 10 || f.Py(Y) >= im.height - f.margin - 10) continue;
    Line(im, 0, f.Py(Y), im.width - 1, f.Py(Y), 0, grid);
    Text(im, 3, static_cast<int>(f.Py(Y)) + 3, std::to_string(Y), 2, label);
  }
}

void DrawPath(Image& im, const PlotFrame& f, const std::vector<fish::sim::Vec3>& path, int radius,
              const Rgb& c) {
  for (size_t i = 1; i < path.size(); ++i)
    Line(im, f.Px(path[i - 1]), f.Py(path[i - 1]), f.Px(path[i]), f.Py(path[i]), radius, c);
}

// Fish 0's heading ticks every simulated second (a quarter body length along the heading) and
// its turns: where each began (green) and ended (red).
void DrawTicksAndTurns(Image& im, const PlotFrame& f, const LiveSim& sim) {
  const Trails& trails = sim.trails();
  const std::vector<fish::sim::Vec3>& path = trails.points(0);
  double next_tick = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (trails.time()[i] + 1e-9 < next_tick) continue;
    next_tick += 1.0;
    const double yaw = trails.yaw(0)[i];
    const double X = path[i].x() / f.L, Y = -path[i].z() / f.L;
    // Heading yaw (left positive): forward = (cos yaw, 0, -sin yaw), so Y grows with sin yaw.
    const int thick = im.width >= 1000 ? 1 : 0;
    Line(im, f.Px(X), f.Py(Y), f.Px(X + 0.4 * std::cos(yaw)), f.Py(Y + 0.4 * std::sin(yaw)), thick,
         kTick);
    Dot(im, static_cast<int>(f.Px(X)), static_cast<int>(f.Py(Y)), 1 + 2 * thick, kTick);
  }
  auto at_time = [&](double t) {
    const auto it = std::lower_bound(trails.time().begin(), trails.time().end(), t);
    return static_cast<size_t>(std::min<std::ptrdiff_t>(
        it - trails.time().begin(), static_cast<std::ptrdiff_t>(path.size()) - 1));
  };
  auto dot = [&](size_t k, const Rgb& c) {
    Dot(im, static_cast<int>(f.Px(path[k])), static_cast<int>(f.Py(path[k])), 5, c);
  };
  for (const auto& turn : sim.controller().turns()) {
    dot(at_time(turn.start_s), kTurnStart);
    if (turn.ended) dot(at_time(turn.end_s), kTurnEnd);
  }
}

// Title and legend, each legend entry in its own colour.
void DrawTitle(Image& im, const PlotFrame& f, const LiveSim& sim, const std::string& name) {
  const int text_scale = im.width >= 1000 ? 2 : 1;
  char title[320];
  if (sim.size() == 1)
    std::snprintf(title, sizeof title,
                  "%s, %.1f s: centre-of-mass path from above (body lengths; x right, fish's "
                  "left up)",
                  name.c_str(), sim.state().time);
  else
    std::snprintf(title, sizeof title,
                  "%s, %.1f s: centre-of-mass paths of %d fish from above (body lengths; x right, "
                  "-z up)",
                  name.c_str(), sim.state().time, sim.size());
  Text(im, f.margin, 6, title, text_scale, {30, 30, 40});
  int lx = f.margin;
  const int ly = 6 + 12 * text_scale;
  std::vector<std::pair<const char*, Rgb>> legend = {
      {sim.size() == 1 ? "path" : "fish 0", kPath},
      {"start", kStart},
      {sim.size() == 1 ? "heading, every 1 s" : "fish 0's heading, every 1 s", kTick},
      {"turn start", kTurnStart},
      {"turn end", kTurnEnd}};
  if (sim.size() > 1) legend.insert(legend.begin() + 1, {"other fish", kOthers[0]});
  for (auto [entry, colour] : legend) {
    Text(im, lx, ly, entry, text_scale, colour);
    lx += (static_cast<int>(std::string(entry).size()) + 4) * 6 * text_scale;
  }
}

}  // namespace

Image PlotTrajectory(const LiveSim& sim, int width, int height, const std::string& name) {
  Image im = Image::Filled(width, height, 3, 250, 250, 247);
  const Trails& trails = sim.trails();
  const PlotFrame f = FramePaths(trails, sim.model().body_length, width, height);
  DrawGrid(im, f);
  // The other fish first, thin, in a cycle of pale colours; fish 0 on top with its marks.
  for (int i = 1; i < trails.fish(); ++i)
    DrawPath(im, f, trails.points(i), 0, kOthers[static_cast<size_t>(i - 1) % kOthers.size()]);
  DrawPath(im, f, trails.points(0), 1, kPath);
  DrawTicksAndTurns(im, f, sim);
  for (int i = trails.fish() - 1; i >= 0; --i) {
    const fish::sim::Vec3& p = trails.points(i).front();
    Dot(im, static_cast<int>(f.Px(p)), static_cast<int>(f.Py(p)), i == 0 ? 4 : 2, kStart);
  }
  DrawTitle(im, f, sim, name);
  return im;
}

}  // namespace fishsim
