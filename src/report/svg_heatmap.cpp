#include "report/svg_heatmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "report/report_format.hpp"

namespace traction::report {

namespace {

std::string esc(const std::string& s) { return svg_text(s); }

std::string num(double v, int decimals) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.*f", decimals, v);
  return b;
}

}  // namespace

std::string diverging_colour(double v) {
  v = std::clamp(std::isfinite(v) ? v : 0.0, -1.0, 1.0);
  // White to #b2182b (red) for v > 0, white to #2166ac (blue) for v < 0.
  const double a = std::abs(v);
  const int r0 = v >= 0 ? 0xb2 : 0x21, g0 = v >= 0 ? 0x18 : 0x66, b0 = v >= 0 ? 0x2b : 0xac;
  auto mix = [&](int c) { return static_cast<int>(std::lround(255 + (c - 255) * a)); };
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", mix(r0), mix(g0), mix(b0));
  return b;
}

std::string HeatMap::svg() const {
  const int nx = static_cast<int>(xcats.size()), ny = static_cast<int>(ycats.size());
  double lim = limit;
  if (!(lim > 0)) {
    lim = 0;
    for (const auto& p : panels)
      for (const auto& row : p.z)
        for (double v : row)
          if (std::isfinite(v)) lim = std::max(lim, std::abs(v));
    if (!(lim > 0)) lim = 1;
  }
  const double L = 64, T = 52, B = 52, gap = 40, barw = 16, R = 110;
  const double cw = std::max<double>(cell_w, 220.0 / std::max(1, nx));  // room for the panel title
  const double pw = nx * cw, ph = ny * cell_h;
  const int np = std::max<int>(1, static_cast<int>(panels.size()));
  const double W = L + np * pw + (np - 1) * gap + R, H = T + ph + B;
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='20' text-anchor='middle' font-size='14'>" << esc(title) << "</text>\n";
  for (int pi = 0; pi < static_cast<int>(panels.size()); ++pi) {
    const auto& p = panels[pi];
    const double x0 = L + pi * (pw + gap);
    o << "<text x='" << x0 + pw / 2 << "' y='" << T - 8 << "' text-anchor='middle' font-size='13'>"
      << esc(p.title) << "</text>\n";
    for (int r = 0; r < ny; ++r)
      for (int c = 0; c < nx; ++c) {
        const double v =
            (r < static_cast<int>(p.z.size()) && c < static_cast<int>(p.z[r].size())) ? p.z[r][c] : NAN;
        const double x = x0 + c * cw, y = T + (ny - 1 - r) * cell_h;  // first row at the bottom
        const bool ok = std::isfinite(v);
        o << "<rect x='" << x << "' y='" << y << "' width='" << cw << "' height='" << cell_h << "' fill='"
          << (ok ? diverging_colour(v / lim) : std::string("#ddd")) << "' stroke='white'/>\n";
        std::string label = ok ? num(v, decimals) : "–";
        if (r < static_cast<int>(p.marks.size()) && c < static_cast<int>(p.marks[r].size()))
          label += p.marks[r][c];
        const bool dark = ok && std::abs(v / lim) > 0.6;
        o << "<text x='" << x + cw / 2.0 << "' y='" << y + cell_h / 2.0 + 4 << "' text-anchor='middle' "
          << "font-size='10' fill='" << (dark ? "white" : "black") << "'>" << esc(label) << "</text>\n";
      }
    o << "<rect x='" << x0 << "' y='" << T << "' width='" << pw << "' height='" << ph
      << "' fill='none' stroke='black'/>\n";
    for (int c = 0; c < nx; ++c)
      o << "<text x='" << x0 + (c + 0.5) * cw << "' y='" << T + ph + 16 << "' text-anchor='middle'>"
        << esc(xcats[c]) << "</text>\n";
    if (pi == 0)
      for (int r = 0; r < ny; ++r)
        o << "<text x='" << x0 - 6 << "' y='" << T + (ny - 1 - r + 0.5) * cell_h + 4 << "' text-anchor='end'>"
          << esc(ycats[r]) << "</text>\n";
    o << "<text x='" << x0 + pw / 2 << "' y='" << H - 14 << "' text-anchor='middle'>" << esc(xlabel)
      << "</text>\n";
  }
  o << "<text transform='translate(16," << T + ph / 2 << ") rotate(-90)' text-anchor='middle'>" << esc(ylabel)
    << "</text>\n";
  // Colour bar.
  const double bx = L + np * pw + (np - 1) * gap + 24;
  const int steps = 40;
  for (int i = 0; i < steps; ++i) {
    const double v = 1.0 - 2.0 * (i + 0.5) / steps;
    o << "<rect x='" << bx << "' y='" << T + i * ph / steps << "' width='" << barw << "' height='"
      << ph / steps + 0.5 << "' fill='" << diverging_colour(v) << "'/>\n";
  }
  o << "<rect x='" << bx << "' y='" << T << "' width='" << barw << "' height='" << ph
    << "' fill='none' stroke='black'/>\n";
  for (double f : {1.0, 0.0, -1.0})
    o << "<text x='" << bx + barw + 4 << "' y='" << T + (1 - f) / 2 * ph + 4 << "'>" << num(f * lim, decimals)
      << "</text>\n";
  o << "<text x='" << bx + barw / 2 << "' y='" << T + ph + 16 << "' text-anchor='middle'>" << esc(unit)
    << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace traction::report
