// Optional per-phase timers for performance work (docs/performance.md, "Where
// the time goes"). Compiled in, off unless asked: set_phase_timers(true) or the
// environment variable TRACTION_PHASE_TIMERS=1 at start-up. When off, a
// ScopedPhase is one relaxed atomic load and a not-taken branch; no clock is
// read. The timers only read a clock and add to thread-local totals: they never
// change what is computed, so results stay bit-identical with them on or off.
#pragma once
#include <array>
#include <atomic>
#include <chrono>
#include <string>

namespace traction {

/// Where a step's time goes. The phases do not overlap.
enum class Phase {
  core_forces,    ///< ForceModel::evaluate/commit without the contacts: laws, ligaments, halter
  contacts,       ///< the core's contact loads and an engine's contact rows
  mass_matrix,    ///< forming the joint-space mass matrix (and K, C) in an adapter
  factorisation,  ///< factoring and solving an adapter's linear system
  engine_step,    ///< the engine's own step (Bullet's ABA + position step, dWorldStep)
  adapter,        ///< the rest of an adapter: applying loads, reading the state back
  count
};
constexpr int kPhaseCount = static_cast<int>(Phase::count);
const char* phase_name(Phase p);

/// Seconds and entries per phase, for the calling thread.
struct PhaseTotals {
  std::array<double, kPhaseCount> seconds{};
  std::array<long long, kPhaseCount> calls{};
};

namespace phase_detail {
extern std::atomic<bool> g_enabled;
PhaseTotals& thread_totals();
}  // namespace phase_detail

inline bool phase_timers_enabled() { return phase_detail::g_enabled.load(std::memory_order_relaxed); }
void set_phase_timers(bool on);
/// The calling thread's totals since the last reset.
PhaseTotals phase_totals();
void reset_phase_totals();

/// Adds the time from construction to destruction to `p` when the timers are on.
class ScopedPhase {
 public:
  explicit ScopedPhase(Phase p) : p_(p), on_(phase_timers_enabled()) {
    if (on_) t0_ = std::chrono::steady_clock::now();
  }
  ~ScopedPhase() { stop(); }
  /// Ends the phase now (the destructor then adds nothing).
  void stop() {
    if (!on_) return;
    on_ = false;
    PhaseTotals& t = phase_detail::thread_totals();
    const int i = static_cast<int>(p_);
    t.seconds[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    ++t.calls[i];
  }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  Phase p_;
  bool on_;
  std::chrono::steady_clock::time_point t0_{};
};

}  // namespace traction
