// Sweeps: a grid of trials kept on disk (traction::run_sweep), resumable,
// with the GIL released while the C++ workers run.
#include <pybind11/stl.h>

#include "common.hpp"
#include "report/trial_output.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction::python {

void bind_sweep(py::module_& m) {
  m.def(
      "sweep",
      [](const std::string& out, const std::vector<std::string>& models,
         const std::vector<std::pair<std::vector<std::pair<std::string, double>>,
                                     std::vector<std::pair<std::string, double>>>>& variants,
         const std::vector<std::string>& devices, const std::vector<double>& angles_deg,
         const std::vector<double>& forces_n, const py::list& protocols,
         const std::vector<std::string>& engines, int substeps, bool allow_out_of_range, int jobs) {
        SweepGrid g;
        g.models = models;
        g.variants.clear();
        for (const auto& [scales, sets] : variants) g.variants.push_back({scales, sets});
        g.devices = devices;
        g.angles_deg = angles_deg;
        g.forces_N = forces_n;
        g.protocols.clear();
        for (const auto& p : protocols) g.protocols.push_back(protocol_from(p));
        g.engines = engines;
        g.substeps = substeps;
        g.allow_out_of_range = allow_out_of_range;
        const std::vector<SweepTrial> trials = expand_grid(g);
        SweepOptions o;
        o.out_dir = out;
        o.jobs = jobs;
        SweepSummary s;
        {
          GilFree nogil;
          s = run_sweep(trials, o);
        }
        py::dict d;
        d["total"] = s.total;
        d["computed"] = s.computed;
        d["skipped"] = s.skipped;
        d["failed"] = s.failed;
        d["corrupted"] = s.corrupted;
        d["not_run"] = s.not_run;
        d["complete"] = s.complete();
        d["elapsed_s"] = s.elapsed_s;
        d["csv_path"] = s.csv_path;
        py::list records;
        for (const auto& r : s.records) {
          py::dict x, inputs;
          x["key"] = r.key;
          for (const auto& [k, v] : r.inputs) inputs[py::str(k)] = v;
          x["inputs"] = inputs;
          x["ok"] = r.ok;
          x["error"] = r.error;
          x["summary"] = r.ok ? to_python(report::summary_json(r.result)) : py::none();
          records.append(x);
        }
        d["records"] = records;
        return d;
      },
      py::arg("out"), py::arg("models"), py::arg("variants"), py::arg("devices"), py::arg("angles_deg"),
      py::arg("forces_n"), py::arg("protocols"), py::arg("engines"), py::arg("substeps"),
      py::arg("allow_out_of_range"), py::arg("jobs"));
}

}  // namespace traction::python
