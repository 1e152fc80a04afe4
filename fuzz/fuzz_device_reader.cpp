// Fuzz target: a device file read and validated (load_device's path).
#include "fuzz_file.hpp"
#include "traction/parse/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace traction;
  const std::string path = fuzz::input_file(data, size, ".xml");
  try {
    load_device(path);
  } catch (const ModelError&) {
  }
  return 0;
}
