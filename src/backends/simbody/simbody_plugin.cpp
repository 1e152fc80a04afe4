// The Simbody backend as a loadable module (traction-simbody.so): the
// `traction` command, the tests and the Python module load it with dlopen the
// first time the "simbody" engine is asked for (builtin_backends.cpp), so a
// process that never uses Simbody does not pay for loading Simbody's three
// libraries (about 0.011 s of dynamic relocations per process start,
// docs/performance.md). The C entry point hands over a Backend the caller owns.
#include "simbody_backend.hpp"

extern "C" __attribute__((visibility("default"))) traction::Backend* traction_simbody_plugin_create() {
  return traction::make_simbody_backend().release();
}
