// ODE's process-wide state, in one place.
//
// What is global in ODE 0.16 as built by Debian (dGetConfiguration():
// "ODE_EXT_threading ODE_THR_builtin_impl ODE_double_precision", no OU):
//  - the library's initialisation (dInitODE2 may be called only once until
//    dCloseODE): done here once per process and never closed;
//  - the error, debug and message handlers (dSetErrorHandler ...): left at
//    ODE's defaults (print and abort on internal errors);
//  - dRand's seed (used only by dWorldQuickStep, which this backend never calls);
//  - collision-detection caches (global without OU; no geoms are created here).
// Everything a Simulation steps (world, bodies, joints, the step's memory arena)
// belongs to its own dWorld, so Simulations on different threads do not share
// mutable state. Each thread still registers with ODE once
// (dAllocateODEDataForThread), which ensure_ode_ready() does.
#pragma once

namespace traction::ode_detail {

/// Initialises ODE (once per process) and this thread's ODE data (once per thread).
void ensure_ode_ready();

}  // namespace traction::ode_detail
