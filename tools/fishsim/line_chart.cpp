#include "fishsim/line_chart.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace fishsim {
namespace {

using fish::render::Image;

// Ticks at round numbers (1, 2 or 5 x 10^k) covering [lo, hi], about `want` of them.
std::vector<double> Ticks(double lo, double hi, int want) {
  const double raw = (hi - lo) / want;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
    t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

std::string Label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The span of the finite values, widened when flat.
void Span(const std::vector<ChartSeries>& series, bool of_x, double& lo, double& hi) {
  lo = INFINITY;
  hi = -INFINITY;
  for (const ChartSeries& s : series)
    for (size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      const double v = of_x ? s.x[k] : s.y[k];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 1, hi += 1;
}

}  // namespace

Rgb SeriesColour(size_t k) {
  static const std::array<Rgb, 8> kColours{Rgb{30, 90, 170},  Rgb{220, 110, 20}, Rgb{40, 150, 60},
                                           Rgb{200, 40, 50},  Rgb{130, 80, 170}, Rgb{140, 90, 60},
                                           Rgb{210, 90, 170}, Rgb{90, 90, 90}};
  return kColours[k % kColours.size()];
}

Image LineChart(const ChartSpec& spec) {
  Image im = Image::Filled(spec.width, spec.height, 3, 255, 255, 255);
  const Rgb ink{40, 40, 50}, grid{225, 227, 232}, soft{110, 110, 120};
  const int left = 90, right = 24, top = 56, bottom = 64;
  const double pw = spec.width - left - right, ph = spec.height - top - bottom;
  double x0, x1, y0, y1;
  Span(spec.series, true, x0, x1);
  Span(spec.series, false, y0, y1);
  const double pad = 0.04 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto py = [&](double y) { return top + (y1 - y) / (y1 - y0) * ph; };
  // Grid and tick labels.
  for (double t : Ticks(x0, x1, 8)) {
    Line(im, px(t), top, px(t), top + ph, 0, grid);
    const std::string s = Label(t);
    Text(im, static_cast<int>(px(t)) - TextWidth(s, 2) / 2, top + static_cast<int>(ph) + 8, s, 2,
         soft);
  }
  for (double t : Ticks(y0, y1, 6)) {
    Line(im, left, py(t), left + pw, py(t), 0, grid);
    const std::string s = Label(t);
    Text(im, left - 8 - TextWidth(s, 2), static_cast<int>(py(t)) - 6, s, 2, soft);
  }
  // Axes, labels, title.
  Line(im, left, top + ph, left + pw, top + ph, 0, ink);
  Line(im, left, top, left, top + ph, 0, ink);
  Text(im, left + static_cast<int>(pw) / 2 - TextWidth(spec.x_label, 2) / 2, spec.height - 30,
       spec.x_label, 2, ink);
  Text(im, left, top - 22, spec.y_label, 2, ink);
  Text(im, 12, 8, spec.title, 2, ink);
  // The series, then the legend at the top right.
  for (const ChartSeries& s : spec.series) {
    bool pen = false;
    double lx = 0, ly = 0;
    for (size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        pen = false;
        continue;
      }
      const double cx = px(s.x[k]), cy = py(s.y[k]);
      if (pen) Line(im, lx, ly, cx, cy, 1, s.colour);
      Dot(im, static_cast<int>(std::lround(cx)), static_cast<int>(std::lround(cy)), 3, s.colour);
      pen = true;
      lx = cx;
      ly = cy;
    }
  }
  int ly = 30;
  for (const ChartSeries& s : spec.series) {
    const int w = TextWidth(s.label, 2);
    const int lx = spec.width - right - w - 30;
    Line(im, lx, ly + 6, lx + 20, ly + 6, 1, s.colour);
    Text(im, lx + 26, ly, s.label, 2, s.colour);
    ly += 20;
  }
  return im;
}

}  // namespace fishsim
