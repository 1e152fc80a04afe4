// traction: multibody simulation of cervical traction therapy.
// The engine-free core (link traction::core): the model and its force laws,
// the mechanics, the file readers and the trial runner. The analysis layer
// (calibration, effects, discovery) is traction/analysis.hpp, the sweep
// engine traction/sweep/sweep.hpp.
#pragma once
#include "traction/mechanics/kinematics.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/mechanics/sensors.hpp"
#include "traction/model/device.hpp"
#include "traction/model/diagnostics.hpp"
#include "traction/model/force_laws.hpp"
#include "traction/model/geometry.hpp"
#include "traction/model/model.hpp"
#include "traction/model/units.hpp"
#include "traction/parse/measured_data.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/backend.hpp"
#include "traction/sim/batch.hpp"
#include "traction/sim/engine_comparison.hpp"
#include "traction/sim/trial.hpp"
