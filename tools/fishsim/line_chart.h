#pragma once
// A line chart as an RGB image: series of (x, y) points on linear axes with round-numbered
// ticks, axis labels, a title and a legend. The tuner's convergence.png and the sweep's plot.

#include <string>
#include <vector>

#include "fish/render/image.h"
#include "fishsim/plot_draw.h"

namespace fishsim {

/// One curve: points joined in order (a non-finite y breaks the line), each marked by a dot.
struct ChartSeries {
  std::string label;        ///< Legend text.
  std::vector<double> x;    ///< Abscissae, in the x axis's unit.
  std::vector<double> y;    ///< Ordinates (same size), in the y axis's unit; NaN = no point.
  Rgb colour{30, 90, 170};  ///< Line and dot colour.
};

/// What to draw.
struct ChartSpec {
  std::string title;                ///< The line above the plot.
  std::string x_label;              ///< Under the x axis.
  std::string y_label;              ///< Above the y axis.
  std::vector<ChartSeries> series;  ///< Drawn in order (the last on top).
  int width = 960;                  ///< Pixels, >= 200.
  int height = 600;                 ///< Pixels, >= 150.
};

/// Draws the chart. The axes span every finite point (a flat range is widened by 1 each way).
fish::render::Image LineChart(const ChartSpec& spec);

/// A distinct colour for series k of a chart (a cycle of 8).
Rgb SeriesColour(size_t k);

}  // namespace fishsim
