// Trials: one, or a batch on the library's threads (traction::run_trials),
// with the GIL released while C++ runs. Results are the command line's:
// summary_json() (what `traction run --json` prints) and the time series as
// numpy arrays in the units of series.csv.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "common.hpp"
#include "report/trial_output.hpp"
#include "traction/analysis/discrepancy.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/batch.hpp"
#include "traction/sim/engine_comparison.hpp"

namespace traction::python {
namespace {

/// The model of a trial: a name or file read as `traction run --model` reads
/// it, or a ModelSpec; then the scales and sets in their order; compiled.
ModelPtr model_from(const py::handle& model, const py::dict& scale, const py::dict& set) {
  ModelSpec spec;
  if (py::isinstance<py::str>(model)) {
    const std::string name = model.cast<std::string>();
    Diagnostics d;
    spec = read_model_file(resolve_model_path(name), d);
    d.throw_if_errors("cannot read model '" + name + "'");
  } else {
    spec = model.cast<ModelSpec>();
  }
  for (const auto& [g, f] : scale) scale_group(spec, g.cast<std::string>(), f.cast<double>());
  for (const auto& [n, v] : set) set_parameter(spec, n.cast<std::string>(), v.cast<double>());
  return Model::compile(std::move(spec));
}

/// A TrialSpec from the keyword dict the Python layer builds (every key present).
TrialSpec trial_from(const py::dict& kw) {
  TrialSpec t;
  t.model = model_from(kw["model"], kw["scale"].cast<py::dict>(), kw["set"].cast<py::dict>());
  const py::handle dev = kw["device"];
  t.device = py::isinstance<py::str>(dev) ? load_device(dev.cast<std::string>()) : dev.cast<DeviceSpec>();
  t.angle = deg2rad(kw["angle_deg"].cast<double>());
  t.force = kw["force_n"].cast<double>();
  t.protocol = protocol_from(kw["protocol"]);
  if (!kw["dt_s"].is_none()) t.protocol.dt = kw["dt_s"].cast<double>();
  t.engine = kw["engine"].cast<std::string>();
  t.substeps = kw["substeps"].cast<int>();
  t.allow_out_of_range = kw["allow_out_of_range"].cast<bool>();
  t.series_stride = kw["series_stride"].cast<int>();
  return t;
}

py::array_t<double> vector_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// The series as series_csv() writes it: t_s, force_N, hip_deg, per segment
/// anterior/posterior change in mm (rows x segments), and the C2-C7 sums.
py::dict series_arrays(const TrialResult& r) {
  const auto n = static_cast<py::ssize_t>(r.series.size());
  const auto k = static_cast<py::ssize_t>(r.changes.names.size());
  std::vector<double> t, f, hip, ant_sum, post_sum;
  py::array_t<double> ant({n, k}), post({n, k});
  auto a = ant.mutable_unchecked<2>();
  auto p = post.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const SeriesRow& row = r.series[static_cast<std::size_t>(i)];
    t.push_back(row.t);
    f.push_back(row.force);
    hip.push_back(rad2deg(row.hip_angle));
    SidePair tot;
    for (py::ssize_t s = 0; s < k; ++s) {
      const SidePair c = static_cast<std::size_t>(s) < row.change.size() ? row.change[s] : SidePair{};
      a(i, s) = c.anterior * 1e3;
      p(i, s) = c.posterior * 1e3;
      tot += c;
    }
    ant_sum.push_back(tot.anterior * 1e3);
    post_sum.push_back(tot.posterior * 1e3);
  }
  py::dict d;
  d["segments"] = r.changes.names;
  d["t_s"] = vector_array(t);
  d["force_n"] = vector_array(f);
  d["hip_deg"] = vector_array(hip);
  d["anterior_mm"] = ant;
  d["posterior_mm"] = post;
  d["c2c7_anterior_mm"] = vector_array(ant_sum);
  d["c2c7_posterior_mm"] = vector_array(post_sum);
  return d;
}

py::tuple result_to_python(const TrialResult& r) {
  return py::make_tuple(to_python(report::summary_json(r)), series_arrays(r));
}

}  // namespace

void bind_trial(py::module_& m) {
  py::class_<Protocol>(m, "Protocol", "A trial protocol: settling, baseline, load profile, measurement (SI)")
      .def(py::init([](const std::string& name) { return discovery_protocol(name); }),
           py::arg("name") = "ch45")
      .def_readwrite("name", &Protocol::name)
      .def_readwrite("dt_s", &Protocol::dt)
      .def_readwrite("settle_s", &Protocol::settle_s)
      .def_readwrite("settle_max_s", &Protocol::settle_max_s)
      .def_readwrite("rest_speed_m_s", &Protocol::rest_speed)
      .def_readwrite("baseline_window_s", &Protocol::baseline_window_s)
      .def_readwrite("measure_window_s", &Protocol::measure_window_s)
      .def_property(
          "start_at_rest", [](const Protocol& p) { return std::string(start_at_rest_name(p.start_at_rest)); },
          [](Protocol& p, const std::string& v) { p.start_at_rest = start_at_rest_from_name(v); })
      .def_readwrite("settle_at_rest_s", &Protocol::settle_at_rest_s)
      .def_property(
          "ramp_s", [](const Protocol& p) { return p.profile.ramp_s; },
          [](Protocol& p, double v) { p.profile.ramp_s = v; })
      .def_property(
          "hold_s", [](const Protocol& p) { return p.profile.hold_s; },
          [](Protocol& p, double v) { p.profile.hold_s = v; })
      .def_property_readonly("duration_s", [](const Protocol& p) { return p.profile.duration(); })
      .def("__repr__", [](const Protocol& p) {
        return "Protocol('" + p.name + "', dt_s=" + std::to_string(p.dt) +
               ", settle_s=" + std::to_string(p.settle_s) + ".." + std::to_string(p.settle_max_s) +
               ", ramp_s=" + std::to_string(p.profile.ramp_s) +
               ", hold_s=" + std::to_string(p.profile.hold_s) + ")";
      });

  m.def("run_trial", [](const py::dict& kw) {
    const TrialSpec t = trial_from(kw);
    TrialResult r;
    {
      GilFree nogil;
      r = run_trial(t);
    }
    return result_to_python(r);
  });

  m.def(
      "run_trials",
      [](const py::list& trials, int jobs) {
        std::vector<TrialSpec> specs;
        for (const auto& kw : trials) specs.push_back(trial_from(kw.cast<py::dict>()));
        std::vector<BatchItem> items;
        {
          GilFree nogil;
          BatchOptions o;
          o.jobs = jobs;
          items = run_trials(specs, o);
        }
        py::list out;
        for (const auto& it : items)
          out.append(it.ok() ? py::object(result_to_python(it.result)) : py::object(py::str(it.error)));
        return out;
      },
      py::arg("trials"), py::arg("jobs"));

  m.def("engines", &available_backends);
  m.def("registered_engines", &registered_backends);
  m.def("protocols", [] {
    auto p = protocol_names();
    p.push_back("quick");
    return p;
  });

  m.def(
      "compare_engines",
      [](const py::dict& kw, const std::vector<std::string>& engines) {
        const TrialSpec t = trial_from(kw);
        ConfigurationAgreement a;
        {
          GilFree nogil;
          a = compare_engines(t, engines);
        }
        py::dict d;
        d["label"] = a.label;
        d["max_diff_mm"] = a.max_diff_m * 1e3;
        d["max_rel"] = a.max_rel;
        d["worst"] = a.worst;
        d["series_max_rel"] = a.series_max_rel;
        d["within_tolerance"] = a.within_tolerance;
        d["at_rest"] = a.at_rest;
        d["ok"] = a.ok();
        py::dict runs;
        for (const auto& r : a.runs) runs[py::str(r.engine)] = result_to_python(r.result);
        d["runs"] = runs;
        return d;
      },
      py::arg("trial"), py::arg("engines"));
}

}  // namespace traction::python
