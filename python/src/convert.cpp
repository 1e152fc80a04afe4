// JSON to Python, the GIL release with its counter, and the exceptions.
#include <atomic>

#include "common.hpp"
#include "traction/analysis/discrepancy.hpp"
#include "traction/model/diagnostics.hpp"

namespace traction::python {

py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null:
      return py::none();
    case nlohmann::ordered_json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::ordered_json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::ordered_json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::ordered_json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return py::object(std::move(l));
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return py::object(std::move(d));
    }
    default:
      throw std::runtime_error("unsupported JSON value: " + j.dump());
  }
}

namespace {
std::atomic<int> g_active{0}, g_peak{0};
}

GilFree::GilFree() {
  const int now = ++g_active;
  int peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
}

GilFree::~GilFree() { --g_active; }

Protocol protocol_from(const py::handle& h) {
  if (py::isinstance<py::str>(h)) return discovery_protocol(h.cast<std::string>());
  return h.cast<Protocol>();
}

void bind_errors(py::module_& m) {
  static py::exception<ModelError> model_error(m, "ModelError", PyExc_ValueError);
  static py::exception<DivergenceError> divergence_error(m, "DivergenceError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      // The exception carries every diagnostic with its file and line.
      py::list diags;
      for (const auto& d : e.diagnostics().items()) {
        py::dict x;
        x["severity"] = d.severity == Severity::error ? "error" : "warning";
        x["file"] = d.loc.file;
        x["line"] = d.loc.line;
        x["element"] = d.element;
        x["message"] = d.message;
        x["text"] = d.str();
        diags.append(x);
      }
      py::object cls = py::reinterpret_borrow<py::object>(model_error.ptr());
      py::object exc = cls(py::str(e.what()));
      exc.attr("diagnostics") = diags;
      PyErr_SetObject(model_error.ptr(), exc.ptr());
    } catch (const DivergenceError& e) {
      divergence_error(e.what());
    }
  });
  m.def(
      "_gil_free_calls", [] { return py::make_tuple(g_active.load(), g_peak.load()); },
      "(active, peak): calls inside C++ without the GIL now and the most at once (for the tests)");
  m.def(
      "_reset_gil_free_peak", [] { g_peak = g_active.load(); }, "resets the peak of _gil_free_calls()");
}

}  // namespace traction::python
