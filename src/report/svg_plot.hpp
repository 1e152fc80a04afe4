// Minimal SVG figures: line plots with axes, and sagittal spine pictures.
// Plain SVG so every browser and Markdown viewer shows them; no plotting
// dependency needed for a handful of figure types.
#pragma once
#include <string>
#include <vector>

#include "traction/sim/trial.hpp"

namespace traction::report {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool dashed = false;
  bool markers = false;
  std::vector<double> err{};  ///< optional ± spread per point (NaN = none), drawn as bars
};

struct LinePlot {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  int width = 640, height = 400;
  std::string svg() const;
};

/// Grouped bars: one group per category, one bar per series; a series may
/// also carry reference values drawn as black markers over its bars.
struct BarSeries {
  std::string label;
  std::vector<double> values;
  std::string color = "#1f77b4";
  std::vector<double> reference;  ///< optional, same length as values (NaN = none)
};
struct BarChart {
  std::string title, ylabel, xlabel = "segment", reference_label = "measured";
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
  int width = 640, height = 400;
  std::string svg() const;
};

/// A colour from a fixed palette.
std::string palette(int i);

/// "C23" -> "C2–C3" (a segment's name for readers); other names unchanged.
std::string segment_label(const std::string& name);

/// The spine in the sagittal plane at baseline (grey) and during traction
/// (blue), each vertebra drawn as its endplates and its disc-height sensors,
/// in chair coordinates, with the pull direction, a scale bar per panel, the
/// enlargement of the right panel and the vertebrae's names.
std::string spine_picture_svg(const Model& m, const TrialResult& r, const std::string& title);

}  // namespace traction::report
