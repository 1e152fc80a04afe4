// traction: multibody simulation of cervical traction therapy.
#pragma once
#include "traction/backend.hpp"
#include "traction/device.hpp"
#include "traction/diagnostics.hpp"
#include "traction/force_laws.hpp"
#include "traction/geometry.hpp"
#include "traction/kinematics.hpp"
#include "traction/loads.hpp"
#include "traction/model.hpp"
#include "traction/model_io.hpp"
#include "traction/sensors.hpp"
#include "traction/trial.hpp"
#include "traction/units.hpp"
