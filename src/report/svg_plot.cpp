#include "report/svg_plot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "report/report_format.hpp"

namespace traction::report {

namespace {

std::string esc(const std::string& s) { return svg_text(s); }

/// A tick's label: as many decimals as the step needs, and 0 for the
/// rounding residue of an accumulated step (never "-0" or "-2.8e-17").
std::string tick_label(double t, double step) {
  if (std::abs(t) < 1e-9 * step) t = 0;
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", std::min(decimals, 6), t);
  std::string out = b;
  if (out.find_first_not_of("-0.") == std::string::npos && out[0] == '-') out.erase(0, 1);
  return out;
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
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      const double e = i < s.err.size() && std::isfinite(s.err[i]) ? s.err[i] : 0.0;
      y0 = std::min(y0, s.y[i] - e);
      y1 = std::max(y1, s.y[i] + e);
    }
  if (x0 > x1) {
    x0 = 0;
    x1 = 1;
    y0 = 0;
    y1 = 1;
  }
  y0 = std::min(y0, 0.0);
  y1 = std::max(y1, 0.0);
  if (x1 - x0 < 1e-12) x1 = x0 + 1;
  if (y1 - y0 < 1e-12) y1 = y0 + 1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  const double L = 70, R = 170, T = 40, B = 55;
  const double pw = width - L - R, ph = height - T - B;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return T + (y1 - y) / (y1 - y0) * ph; };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << width / 2 << "' y='20' text-anchor='middle' font-size='14'>" << esc(title)
    << "</text>\n";
  const double xs = tick_step(x1 - x0), ys = tick_step(y1 - y0);
  for (double t = std::ceil(x0 / xs) * xs; t <= x1 + 1e-9; t += xs)
    o << "<line x1='" << X(t) << "' y1='" << T << "' x2='" << X(t) << "' y2='" << T + ph
      << "' stroke='#eee'/><text x='" << X(t) << "' y='" << T + ph + 16 << "' text-anchor='middle'>"
      << tick_label(t, xs) << "</text>\n";
  for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9; t += ys)
    o << "<line x1='" << L << "' y1='" << Y(t) << "' x2='" << L + pw << "' y2='" << Y(t)
      << "' stroke='#eee'/><text x='" << L - 6 << "' y='" << Y(t) + 4 << "' text-anchor='end'>"
      << tick_label(t, ys) << "</text>\n";
  o << "<line x1='" << L << "' y1='" << Y(0) << "' x2='" << L + pw << "' y2='" << Y(0)
    << "' stroke='#999'/>\n";
  o << "<rect x='" << L << "' y='" << T << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='black'/>\n";
  o << "<text x='" << L + pw / 2 << "' y='" << height - 12 << "' text-anchor='middle'>" << esc(xlabel)
    << "</text>\n";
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
    for (std::size_t i = 0; i < s.x.size() && i < s.err.size(); ++i) {  // ± spread
      if (!std::isfinite(s.err[i])) continue;
      const double x = X(s.x[i]), a = Y(s.y[i] - s.err[i]), b = Y(s.y[i] + s.err[i]);
      o << "<path d='M" << x << " " << a << "V" << b << "M" << x - 4 << " " << a << "h8M" << x - 4 << " " << b
        << "h8' stroke='" << s.color << "' stroke-width='1.2' fill='none'/>\n";
    }
    const double ly = T + 10 + 18 * li++;
    o << "<line x1='" << L + pw + 10 << "' y1='" << ly << "' x2='" << L + pw + 34 << "' y2='" << ly
      << "' stroke='" << s.color << "' stroke-width='2'" << (s.dashed ? " stroke-dasharray='6,4'" : "")
      << "/><text x='" << L + pw + 40 << "' y='" << ly + 4 << "'>" << esc(s.label) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

std::string palette(int i) {
  static const char* c[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                            "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  return c[((i % 8) + 8) % 8];
}

std::string BarChart::svg() const {
  double y0 = 0, y1 = 0;
  for (const auto& s : series) {
    for (double v : s.values) {
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
    for (double v : s.reference)
      if (std::isfinite(v)) {
        y0 = std::min(y0, v);
        y1 = std::max(y1, v);
      }
  }
  if (y1 - y0 < 1e-12) y1 = y0 + 1;
  const double pad = 0.08 * (y1 - y0);
  y0 -= (y0 < 0 ? pad : 0);
  y1 += pad;
  const double L = 70, R = 150, T = 40, B = 55;
  const double pw = width - L - R, ph = height - T - B;
  auto Y = [&](double y) { return T + (y1 - y) / (y1 - y0) * ph; };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << width / 2 << "' y='20' text-anchor='middle' font-size='14'>" << esc(title)
    << "</text>\n";
  const double ys = tick_step(y1 - y0);
  for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9; t += ys)
    o << "<line x1='" << L << "' y1='" << Y(t) << "' x2='" << L + pw << "' y2='" << Y(t)
      << "' stroke='#eee'/><text x='" << L - 6 << "' y='" << Y(t) + 4 << "' text-anchor='end'>"
      << tick_label(t, ys) << "</text>\n";
  const std::size_t nc = categories.size(), ns = std::max<std::size_t>(1, series.size());
  const double gw = pw / std::max<std::size_t>(1, nc), bw = 0.8 * gw / ns;
  for (std::size_t c = 0; c < nc; ++c) {
    const double gx = L + c * gw + 0.1 * gw;
    o << "<text x='" << gx + 0.4 * gw << "' y='" << T + ph + 16 << "' text-anchor='middle'>"
      << esc(categories[c]) << "</text>\n";
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (c >= series[s].values.size()) continue;
      const double v = series[s].values[c], x = gx + s * bw;
      o << "<rect x='" << x << "' y='" << std::min(Y(v), Y(0)) << "' width='" << bw * 0.92 << "' height='"
        << std::abs(Y(v) - Y(0)) << "' fill='" << series[s].color << "'/>\n";
      if (c < series[s].reference.size() && std::isfinite(series[s].reference[c]))
        o << "<rect x='" << x + bw * 0.2 << "' y='" << Y(series[s].reference[c]) - 2 << "' width='"
          << bw * 0.52 << "' height='4' fill='black'/>\n";
    }
  }
  o << "<line x1='" << L << "' y1='" << Y(0) << "' x2='" << L + pw << "' y2='" << Y(0)
    << "' stroke='black'/>\n";
  o << "<rect x='" << L << "' y='" << T << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='black'/>\n";
  o << "<text transform='translate(16," << T + ph / 2 << ") rotate(-90)' text-anchor='middle'>" << esc(ylabel)
    << "</text>\n";
  if (!xlabel.empty())
    o << "<text x='" << L + pw / 2 << "' y='" << height - 10 << "' text-anchor='middle'>" << esc(xlabel)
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

std::string segment_label(const std::string& name) {
  if (name.size() == 3 && name[0] == 'C' && std::isdigit(static_cast<unsigned char>(name[1])) &&
      std::isdigit(static_cast<unsigned char>(name[2])))
    return std::string("C") + name[1] + "\u2013C" + name[2];
  return name;
}

std::string spine_picture_svg(const Model& m, const TrialResult& r, const std::string& title) {
  // Two panels in chair coordinates: the whole subject with the chair's
  // planes and the pull, and the cervical spine enlarged. Grey: baseline;
  // blue: end of traction.
  const int W = 900, H = 640;
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
    << "<text x='" << W / 2 << "' y='20' text-anchor='middle' font-size='14'>" << esc(title) << "</text>\n";
  struct Panel {
    double x0, y0, w, h, scale;  ///< scale: px per m
    Vec2 centre;
    std::string label;
    double bar_m;  ///< scale bar length
    const char* bar_label;
  };
  const Panel panels[2] = {
      {10, 40, 400, 540, 520, {-0.12, 1.08}, "whole subject (chair frame)", 0.1, "10 cm"},
      {420,
       40,
       470,
       540,
       2600,
       {-0.185, 1.19},
       "cervical spine, 5\u00d7 the left panel, C7 held in place",
       0.02,
       "2 cm"}};
  Vec2 shift{0, 0};  // added to chair coordinates (the enlarged panel follows C7)
  auto P = [&](const Panel& p, const Vec2& q_W, bool chair_frame) {
    const Vec2 c = (chair_frame ? q_W : r.scene.world_to_chair(q_W)) + shift;
    return Vec2(p.x0 + p.w / 2 + (c[0] - p.centre[0]) * p.scale,
                p.y0 + p.h / 2 - (c[1] - p.centre[1]) * p.scale);
  };
  auto line = [&](const Panel& p, Vec2 a, Vec2 b, const char* col, double w, bool chair_frame = false) {
    const Vec2 A = P(p, a, chair_frame), B = P(p, b, chair_frame);
    o << "<line x1='" << A[0] << "' y1='" << A[1] << "' x2='" << B[0] << "' y2='" << B[1] << "' stroke='"
      << col << "' stroke-width='" << w << "' stroke-linecap='round'/>\n";
  };
  const int c7 = m.body_index("C7");
  auto follow = [&](const std::vector<Pose2>& poses, bool on) {
    shift = (on && c7 >= 0)
                ? Vec2(r.scene.world_to_chair(r.poses_baseline[c7].p) - r.scene.world_to_chair(poses[c7].p))
                : Vec2(0, 0);
  };
  auto draw = [&](const Panel& p, const std::vector<Pose2>& poses, const char* col, bool follow_c7) {
    follow(poses, follow_c7);
    // Bones: each joint's anchor to both bodies' centres.
    for (int j = 0; j < m.joint_count(); ++j) {
      const int pa = m.joint_parent(j), ch = m.joint_child(j);
      const Vec2 a = poses[ch].to_world(m.anchor_in_child(j));
      if (!m.body(pa).is_base) line(p, poses[pa].p, a, col, 1.2);
      line(p, a, poses[ch].p, col, 1.2);
    }
    // Vertebral bodies: the endplates carrying the sensors.
    for (const auto& s : m.sensors()) {
      line(p, poses[s.upper].to_world(s.ai), poses[s.upper].to_world(s.pi), col, 2.2);
      line(p, poses[s.lower].to_world(s.as), poses[s.lower].to_world(s.ps), col, 2.2);
    }
  };
  const int h = m.halter_body();
  const Vec2 apex = r.poses_traction[h].to_world(m.to_body(h, m.spec().halter.apex_ref));
  for (int pi = 0; pi < 2; ++pi) {
    const Panel& p = panels[pi];
    o << "<rect x='" << p.x0 << "' y='" << p.y0 << "' width='" << p.w << "' height='" << p.h
      << "' fill='none' stroke='#ccc'/><text x='" << p.x0 + 6 << "' y='" << p.y0 + 16 << "'>" << esc(p.label)
      << "</text>\n";
    o << "<svg x='" << p.x0 << "' y='" << p.y0 << "' width='" << p.w << "' height='" << p.h << "' viewBox='"
      << p.x0 << " " << p.y0 << " " << p.w << " " << p.h << "'>\n";
    for (const auto& pl : r.scene.planes) {  // the chair's planes, in chair coordinates
      const Vec2 c = r.scene.world_to_chair(pl.point_W);
      const Vec2 n = rotate(-r.scene.recline, pl.normal_W), t = rotate(kPi / 2, n);
      if (pi == 0) line(p, c - 0.3 * t, c + 0.3 * t, "#c8a165", 3, true);
    }
    draw(p, r.poses_baseline, "#999", pi == 1);
    draw(p, r.poses_traction, "#1f77b4", pi == 1);
    if (pi == 0) {  // the pull from the apex, short enough to stay inside the panel
      line(p, apex, apex + 0.06 * r.scene.pull_dir_W, "#d62728", 2.5);
      const Vec2 e = P(p, apex + 0.06 * r.scene.pull_dir_W, false);
      o << "<text x='" << e[0] + 6 << "' y='" << e[1] + 4 << "' fill='#d62728'>pull " << r.force
        << " N</text>\n";
    } else {  // names of the vertebrae, to the right (anterior) of each
      for (int b = 0; b < m.body_count(); ++b) {
        bool vertebra = false;
        for (const auto& s : m.sensors()) vertebra = vertebra || s.upper == b || s.lower == b;
        if (!vertebra) continue;
        const Vec2 q = P(p, r.poses_traction[b].p, false);
        o << "<text x='" << q[0] + 34 << "' y='" << q[1] + 4 << "' fill='#333'>" << esc(m.body(b).name)
          << "</text>\n";
      }
    }
    o << "</svg>\n";
    // Scale bar in the panel's lower left corner.
    const double bx = p.x0 + 14, by = p.y0 + p.h - 16, bl = p.bar_m * p.scale;
    o << "<path d='M" << bx << " " << by - 4 << "v4h" << bl
      << "v-4' stroke='#222' stroke-width='1.5' fill='none'/>"
      << "<text x='" << bx + bl / 2 << "' y='" << by - 7 << "' text-anchor='middle'>" << p.bar_label
      << "</text>\n";
    if (pi == 1) {  // the pull's direction (its line starts at the halter, above this panel)
      const Vec2 d = rotate(-r.scene.recline, r.scene.pull_dir_W);
      const double ax = p.x0 + p.w - 40, ay = p.y0 + 60;
      o << "<line x1='" << ax << "' y1='" << ay << "' x2='" << ax + 30 * d[0] << "' y2='" << ay - 30 * d[1]
        << "' stroke='#d62728' stroke-width='2.5' stroke-linecap='round'/><circle cx='" << ax << "' cy='"
        << ay << "' r='3' fill='#d62728'/><text x='" << ax + 10 << "' y='" << ay + 18
        << "' text-anchor='end' fill='#d62728'>pull direction</text>\n";
    }
  }
  o << "<text x='14' y='" << H - 30 << "' fill='#999'>grey: baseline (before traction)</text><text x='14' y='"
    << H - 12
    << "' fill='#1f77b4'>blue: end of traction; red: pull; brown: chair planes; anterior to the "
       "right</text>\n"
       "</svg>\n";
  return o.str();
}

}  // namespace traction::report
