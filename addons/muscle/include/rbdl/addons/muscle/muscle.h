/// @file
/// Umbrella header of the muscle add-on (and of the fitting toolkit when
/// RBDL_BUILD_ADDON_MUSCLE_FITTING is defined).
#ifndef RBDL_MUSCLE_H
#define RBDL_MUSCLE_H

#include "rbdl/addons/muscle/Millard2016TorqueMuscle.h"
#include "rbdl/addons/muscle/MuscleFunctionFactory.h"
#include "rbdl/addons/muscle/TorqueMuscleFunctionFactory.h"
#include "rbdl/addons/muscle/csvtools.h"
#include <rbdl/rbdl_config.h>
#ifdef RBDL_BUILD_ADDON_MUSCLE_FITTING
#include "rbdl/addons/muscle/TorqueMuscleFittingToolkit.h"
#endif

#endif
