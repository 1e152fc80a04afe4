// Fuzz target: the sweep grid file (JSON), parsed and checked (not expanded:
// expanding loads models from disk, which the model target covers).
#include <stdexcept>
#include <string>

#include "traction/sweep/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    traction::parse_sweep_grid(std::string(reinterpret_cast<const char*>(data), size), "input.json");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
