// traction's analysis layer (link traction::analysis): calibration against
// measured data, the candidate effects, synthetic data and the discrepancy
// workflow. Includes the core (traction/traction.hpp) too.
#pragma once
#include "traction/analysis/calibration.hpp"
#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/effects.hpp"
#include "traction/analysis/naming.hpp"
#include "traction/traction.hpp"
