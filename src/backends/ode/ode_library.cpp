#include "ode_library.hpp"

#include <ode/ode.h>

#include <mutex>
#include <stdexcept>

namespace traction::ode_detail {

void ensure_ode_ready() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!dInitODE2(0)) throw std::runtime_error("ODE: dInitODE2 failed");
  });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    if (!dAllocateODEDataForThread(dAllocateFlagBasicData))
      throw std::runtime_error("ODE: dAllocateODEDataForThread failed");
    thread_ready = true;
  }
}

}  // namespace traction::ode_detail
