#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace traction::report {

namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

/// "Nice" tick step for a span.
double tick_step(double span) {
  const double raw = span / 6;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

}  // namespace

std::string LinePlot::svg() const {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      x0 = std::min(x0, s.x[i]); x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]); y1 = std::max(y1, s.y[i]);
    }
  if (x0 > x1) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  y0 = std::min(y0, 0.0); y1 = std::max(y1, 0.0);
  if (x1 - x0 < 1e-12) x1 = x0 + 1;
  if (y1 - y0 < 1e-12) y1 = y0 + 1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad; y1 += pad;
  const double L = 70, R = 170, T = 40, B = 55;
  const double pw = width - L - R, ph = height - T - B;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return T + (y1 - y) / (y1 - y0) * ph; };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << width / 2 << "' y='20' text-anchor='middle' font-size='14'>" << esc(title) << "</text>\n";
  const double xs = tick_step(x1 - x0), ys = tick_step(y1 - y0);
  for (double t = std::ceil(x0 / xs) * xs; t <= x1 + 1e-9; t += xs)
    o << "<line x1='" << X(t) << "' y1='" << T << "' x2='" << X(t) << "' y2='" << T + ph
      << "' stroke='#eee'/><text x='" << X(t) << "' y='" << T + ph + 16 << "' text-anchor='middle'>" << num(t)
      << "</text>\n";
  for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9; t += ys)
    o << "<line x1='" << L << "' y1='" << Y(t) << "' x2='" << L + pw << "' y2='" << Y(t)
      << "' stroke='#eee'/><text x='" << L - 6 << "' y='" << Y(t) + 4 << "' text-anchor='end'>" << num(t)
      << "</text>\n";
  o << "<line x1='" << L << "' y1='" << Y(0) << "' x2='" << L + pw << "' y2='" << Y(0) << "' stroke='#999'/>\n";
  o << "<rect x='" << L << "' y='" << T << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='black'/>\n";
  o << "<text x='" << L + pw / 2 << "' y='" << height - 12 << "' text-anchor='middle'>" << esc(xlabel) << "</text>\n";
  o << "<text transform='translate(16," << T + ph / 2 << ") rotate(-90)' text-anchor='middle'>" << esc(ylabel)
    << "</text>\n";
  int li = 0;
  for (const auto& s : series) {
    o << "<polyline fill='none' stroke='" << s.color << "' stroke-width='1.8'"
      << (s.dashed ? " stroke-dasharray='6,4'" : "") << " points='";
    for (std::size_t i = 0; i < s.x.size(); ++i) o << X(s.x[i]) << "," << Y(s.y[i]) << " ";
    o << "'/>\n";
    if (s.markers)
      for (std::size_t i = 0; i < s.x.size(); ++i)
        o << "<circle cx='" << X(s.x[i]) << "' cy='" << Y(s.y[i]) << "' r='3' fill='" << s.color << "'/>\n";
    const double ly = T + 10 + 18 * li++;
    o << "<line x1='" << L + pw + 10 << "' y1='" << ly << "' x2='" << L + pw + 34 << "' y2='" << ly << "' stroke='"
      << s.color << "' stroke-width='2'" << (s.dashed ? " stroke-dasharray='6,4'" : "") << "/><text x='"
      << L + pw + 40 << "' y='" << ly + 4 << "'>" << esc(s.label) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

std::string palette(int i) {
  static const char* c[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  return c[((i % 8) + 8) % 8];
}

std::string BarChart::svg() const {
  double y0 = 0, y1 = 0;
  for (const auto& s : series) {
    for (double v : s.values) { y0 = std::min(y0, v); y1 = std::max(y1, v); }
    for (double v : s.reference)
      if (std::isfinite(v)) { y0 = std::min(y0, v); y1 = std::max(y1, v); }
  }
  if (y1 - y0 < 1e-12) y1 = y0 + 1;
  const double pad = 0.08 * (y1 - y0);
  y0 -= (y0 < 0 ? pad : 0); y1 += pad;
  const double L = 70, R = 150, T = 40, B = 45;
  const double pw = width - L - R, ph = height - T - B;
  auto Y = [&](double y) { return T + (y1 - y) / (y1 - y0) * ph; };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << width / 2 << "' y='20' text-anchor='middle' font-size='14'>" << esc(title) << "</text>\n";
  const double ys = tick_step(y1 - y0);
  for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9; t += ys)
    o << "<line x1='" << L << "' y1='" << Y(t) << "' x2='" << L + pw << "' y2='" << Y(t)
      << "' stroke='#eee'/><text x='" << L - 6 << "' y='" << Y(t) + 4 << "' text-anchor='end'>" << num(t)
      << "</text>\n";
  const std::size_t nc = categories.size(), ns = std::max<std::size_t>(1, series.size());
  const double gw = pw / std::max<std::size_t>(1, nc), bw = 0.8 * gw / ns;
  for (std::size_t c = 0; c < nc; ++c) {
    const double gx = L + c * gw + 0.1 * gw;
    o << "<text x='" << gx + 0.4 * gw << "' y='" << T + ph + 16 << "' text-anchor='middle'>" << esc(categories[c])
      << "</text>\n";
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (c >= series[s].values.size()) continue;
      const double v = series[s].values[c], x = gx + s * bw;
      o << "<rect x='" << x << "' y='" << std::min(Y(v), Y(0)) << "' width='" << bw * 0.92 << "' height='"
        << std::abs(Y(v) - Y(0)) << "' fill='" << series[s].color << "'/>\n";
      if (c < series[s].reference.size() && std::isfinite(series[s].reference[c]))
        o << "<rect x='" << x + bw * 0.2 << "' y='" << Y(series[s].reference[c]) - 2 << "' width='" << bw * 0.52
          << "' height='4' fill='black'/>\n";
    }
  }
  o << "<line x1='" << L << "' y1='" << Y(0) << "' x2='" << L + pw << "' y2='" << Y(0) << "' stroke='black'/>\n";
  o << "<rect x='" << L << "' y='" << T << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='black'/>\n";
  o << "<text transform='translate(16," << T + ph / 2 << ") rotate(-90)' text-anchor='middle'>" << esc(ylabel)
    << "</text>\n";
  int li = 0;
  bool any_ref = false;
  for (const auto& s : series) {
    any_ref = any_ref || !s.reference.empty();
    const double ly = T + 10 + 18 * li++;
    o << "<rect x='" << L + pw + 10 << "' y='" << ly - 6 << "' width='14' height='12' fill='" << s.color
      << "'/><text x='" << L + pw + 30 << "' y='" << ly + 4 << "'>" << esc(s.label) << "</text>\n";
  }
  if (any_ref) {
    const double ly = T + 10 + 18 * li;
    o << "<rect x='" << L + pw + 10 << "' y='" << ly - 2 << "' width='14' height='4' fill='black'/><text x='"
      << L + pw + 30 << "' y='" << ly + 4 << "'>" << esc(reference_label) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

std::string spine_picture_svg(const Model& m, const TrialResult& r, const std::string& title) {
  // Chair coordinates, so both pictures share the frame of the seed's figures.
  const int W = 520, H = 620;
  const double scale = 1500;  // px per m
  const Vec2 centre{-0.17, 1.18};
  auto P = [&](const Vec2& p_W) {
    const Vec2 c = r.scene.world_to_chair(p_W);
    return Vec2(W / 2 + (c[0] - centre[0]) * scale, H / 2 - (c[1] - centre[1]) * scale);
  };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
    << "<text x='" << W / 2 << "' y='20' text-anchor='middle' font-size='14'>" << esc(title) << "</text>\n";
  auto draw = [&](const std::vector<Pose2>& poses, const char* color, double width) {
    for (const auto& s : m.sensors()) {
      for (int side = 0; side < 2; ++side) {
        const int b = side == 0 ? s.upper : s.lower;
        const Vec2 a = poses[b].to_world(side == 0 ? s.ai : s.as), p = poses[b].to_world(side == 0 ? s.pi : s.ps);
        const Vec2 A = P(a), Pp = P(p);
        o << "<line x1='" << A[0] << "' y1='" << A[1] << "' x2='" << Pp[0] << "' y2='" << Pp[1] << "' stroke='"
          << color << "' stroke-width='" << width << "'/>\n";
      }
    }
    for (int b = 0; b < m.body_count(); ++b) {
      const Vec2 c = P(poses[b].p);
      o << "<circle cx='" << c[0] << "' cy='" << c[1] << "' r='" << (m.body(b).mass > 3 ? 5 : 2.5) << "' fill='"
        << color << "'/>\n";
    }
  };
  draw(r.poses_baseline, "#999", 3);
  draw(r.poses_traction, "#1f77b4", 1.5);
  o << "<text x='10' y='" << H - 30 << "' fill='#999'>grey: baseline</text><text x='10' y='" << H - 12
    << "' fill='#1f77b4'>blue: end of traction (chair frame; anterior to the right)</text>\n</svg>\n";
  return o.str();
}

}  // namespace traction::report
