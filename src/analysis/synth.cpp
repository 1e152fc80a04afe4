// Synthetic "measured" data: a model (with effects) simulated on the data grid
// plus deterministic Gaussian noise, in the experiment CSV layout.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "traction/analysis/discrepancy.hpp"
#include "traction/parse/model_io.hpp"

namespace traction {

Protocol quick_protocol() { return fixed_settle_protocol("quick", 1.0, 0.25, 0.25, 2.0, 1.0); }

Protocol discovery_protocol(const std::string& name) {
  return name == "quick" ? quick_protocol() : protocol_by_name(name);
}

MeasuredData synthesize(const SynthOptions& o) {
  ModelSpec spec = load_model_spec(o.model);
  for (const auto& [name, values] : o.effects) apply_effect(spec, *effect_registry().get(name), values);
  return synthesize(spec, o);
}

MeasuredData synthesize(const ModelSpec& spec, const SynthOptions& o) {
  static const char* kSides[] = {"anterior", "posterior"};
  std::vector<FitPoint> pts;
  for (const auto& dev : o.devices)
    for (int s = 0; s < 2; ++s)
      for (const auto& seg : o.segments)
        for (double a : o.angles_deg) pts.push_back({dev, kSides[s], seg, a, 0.0, 1e-3});
  const std::vector<double> y = o.predictor ? o.predictor(spec, pts) : predict(spec, pts, o.predict);
  NormalStream noise(o.seed);
  MeasuredData out;
  out.file = "synthetic:" + spec.name;
  std::map<std::string, double> totals;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double v = y[i] + o.noise_mm * 1e-3 * noise.next();
    out.values.push_back({pts[i].device, pts[i].side, pts[i].segment, pts[i].angle_deg, v, int(i) + 2});
    std::ostringstream k;
    k << pts[i].device << "|" << pts[i].side << "|" << pts[i].angle_deg;
    totals[k.str()] += v;
  }
  // C2–C7 totals (sums of the noisy segments), after each device/side's segments.
  std::vector<MeasuredValue> with;
  for (std::size_t i = 0; i < out.values.size(); ++i) {
    with.push_back(out.values[i]);
    const bool last = i + 1 == out.values.size() || out.values[i + 1].side != out.values[i].side ||
                      out.values[i + 1].position != out.values[i].position;
    if (!last) continue;
    for (double a : o.angles_deg) {
      std::ostringstream k;
      k << out.values[i].position << "|" << out.values[i].side << "|" << a;
      with.push_back({out.values[i].position, out.values[i].side, "C27", a, totals[k.str()], 0});
    }
  }
  out.values = with;
  return out;
}

std::string measured_csv(const MeasuredData& d) {
  std::ostringstream s;
  s << "position,side,segment,angle_deg,change_mm\n";
  for (const auto& v : d.values) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6f", v.change * 1000.0);
    s << v.position << "," << v.side << "," << v.segment << "," << v.angle_deg << "," << b << "\n";
  }
  return s.str();
}

}  // namespace traction
