// Fuzz target: a model file (URDF with <traction>, or a derived <traction>)
// read, validated and, if clean, compiled. Anything but diagnostics or a
// ModelError is a finding (the sanitizers report the rest).
#include <cstdio>
#include <exception>

#include "fuzz_file.hpp"
#include "traction/parse/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace traction;
  const std::string path = fuzz::input_file(data, size, ".urdf");
  Diagnostics d;
  ModelSpec spec = read_model_file(path, d);  // must not throw
  Model::validate(spec, d);
  for (const auto& i : d.items())
    if (i.str().empty()) __builtin_trap();
  if (!d.has_errors()) {
    try {
      Model::compile(spec);
    } catch (const ModelError&) {
    }
  }
  return 0;
}
