// Minimal SVG heat maps (plain SVG, like svg_plot.hpp): one or more panels
// side by side on a common grid and a common diverging colour scale (blue
// negative, white zero, red positive), each cell annotated with its value.
// Used for the angle × force maps of the Chapter 3 sweep (seed Figs. 27/28).
#pragma once
#include <string>
#include <vector>

namespace traction::report {

struct HeatMapPanel {
  std::string title;
  /// z[row][col]: row = y category (drawn bottom to top), col = x category.
  /// NaN = no value (drawn grey).
  std::vector<std::vector<double>> z;
  /// Optional per-cell marks drawn after the value (e.g. "✗"), same shape as z.
  std::vector<std::vector<std::string>> marks;
};

struct HeatMap {
  std::string title, xlabel, ylabel, unit;
  std::vector<std::string> xcats, ycats;
  std::vector<HeatMapPanel> panels;
  /// Colour scale limit: |z| >= limit gets the full colour. <= 0: the largest |z|.
  double limit = 0.0;
  int decimals = 2;  ///< digits of the annotated values
  int cell_w = 46, cell_h = 34;
  std::string svg() const;
};

/// Diverging colour for v in [-1, 1]: blue (-1), white (0), red (+1).
std::string diverging_colour(double v);

}  // namespace traction::report
