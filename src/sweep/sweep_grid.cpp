// A sweep grid: the Cartesian product of models, parameter variants, devices,
// angles, forces, protocols and engines, as a list of trials.
#include <map>
#include <stdexcept>

#include "sweep_internal.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction {

std::string ParameterVariant::label() const {
  std::string s;
  for (const auto& [g, f] : scales) s += (s.empty() ? "" : ";") + g + "*" + sweep_detail::exact(f);
  for (const auto& [n, v] : sets) s += (s.empty() ? "" : ";") + n + "=" + sweep_detail::exact(v);
  return s;
}

std::vector<SweepTrial> expand_grid(const SweepGrid& g) {
  auto need = [](bool ok, const char* axis) {
    if (!ok) throw std::invalid_argument(std::string("sweep grid: '") + axis + "' is empty");
  };
  need(!g.models.empty(), "models");
  need(!g.variants.empty(), "variants");
  need(!g.devices.empty(), "devices");
  need(!g.angles_deg.empty(), "angles");
  need(!g.forces_N.empty(), "forces");
  need(!g.protocols.empty(), "protocols");
  need(!g.engines.empty(), "engines");

  std::vector<DeviceSpec> devices;
  for (const auto& d : g.devices) devices.push_back(load_device(d));
  std::vector<SweepTrial> out;
  for (const auto& model : g.models) {
    const ModelSpec base = load_model_spec(model);
    for (const auto& var : g.variants) {
      ModelSpec spec = base;
      for (const auto& [group, f] : var.scales) scale_group(spec, group, f);
      for (const auto& [name, v] : var.sets) set_parameter(spec, name, v);
      const ModelPtr m = Model::compile(std::move(spec));
      for (const auto& dev : devices)
        for (const double a : g.angles_deg)
          for (const double f : g.forces_N)
            for (const auto& p : g.protocols)
              for (const auto& e : g.engines) {
                SweepTrial t;
                t.spec.model = m;
                t.spec.device = dev;
                t.spec.angle = deg2rad(a);
                t.spec.force = f;
                t.spec.protocol = p;
                t.spec.engine = e;
                t.spec.substeps = g.substeps;
                t.spec.allow_out_of_range = g.allow_out_of_range;
                t.spec.series_stride = g.series_stride;
                t.tags = {{"parameters", var.label()}};
                out.push_back(std::move(t));
              }
    }
  }
  return out;
}

}  // namespace traction
