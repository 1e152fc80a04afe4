#include "traction/model/phase_timer.hpp"

#include <cstdlib>
#include <cstring>

namespace traction {

namespace phase_detail {
namespace {
bool from_environment() {
  const char* e = std::getenv("TRACTION_PHASE_TIMERS");
  return e && *e && std::strcmp(e, "0") != 0;
}
}  // namespace

std::atomic<bool> g_enabled{from_environment()};

PhaseTotals& thread_totals() {
  thread_local PhaseTotals t;
  return t;
}
}  // namespace phase_detail

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::core_forces:
      return "core forces";
    case Phase::contacts:
      return "contacts";
    case Phase::mass_matrix:
      return "mass matrix";
    case Phase::factorisation:
      return "factorisation";
    case Phase::engine_step:
      return "engine step";
    case Phase::adapter:
      return "adapter";
    case Phase::count:
      break;
  }
  return "?";
}

void set_phase_timers(bool on) { phase_detail::g_enabled.store(on, std::memory_order_relaxed); }
PhaseTotals phase_totals() { return phase_detail::thread_totals(); }
void reset_phase_totals() { phase_detail::thread_totals() = PhaseTotals{}; }

}  // namespace traction
