// Shared pieces of the Python bindings: JSON -> Python objects, the GIL
// release used around every long C++ call (with a counter the tests read),
// and the bind_* functions each source file defines.
#pragma once
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

#include "traction/model/model.hpp"
#include "traction/sim/trial.hpp"

namespace traction::python {

namespace py = pybind11;

/// A JSON value as the Python object json.loads would give for its dump()
/// (dict, list, str, int, float, bool, None).
py::object to_python(const nlohmann::ordered_json& j);

/// Releases the GIL for its lifetime and counts the calls that are inside C++
/// without the GIL (active now and the most at once), for the tests:
/// _core._gil_free_calls() returns (active, peak).
class __attribute__((visibility("hidden"))) GilFree {
 public:
  GilFree();
  ~GilFree();
  GilFree(const GilFree&) = delete;
  GilFree& operator=(const GilFree&) = delete;

 private:
  py::gil_scoped_release release_;
};

/// The protocol named or given (a name of protocol_by_name() or "quick", or a
/// bound Protocol object).
Protocol protocol_from(const py::handle& h);

void bind_errors(py::module_& m);
void bind_model(py::module_& m);
void bind_trial(py::module_& m);
void bind_analysis(py::module_& m);
void bind_sweep(py::module_& m);

}  // namespace traction::python
