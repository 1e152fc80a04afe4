// Fuzz target: the measured-data CSV reader.
#include <sstream>

#include "traction/model/diagnostics.hpp"
#include "traction/parse/measured_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    traction::parse_measured_csv(in, "input.csv");
  } catch (const traction::ModelError&) {
  }
  return 0;
}
