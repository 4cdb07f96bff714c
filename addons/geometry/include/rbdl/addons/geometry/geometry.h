/// @file
/// Umbrella header of the geometry add-on.
#ifndef RBDL_GEOMETRY_H
#define RBDL_GEOMETRY_H

#include "rbdl/addons/geometry/Function.h"
#include "rbdl/addons/geometry/SegmentedQuinticBezierToolkit.h"
#include "rbdl/addons/geometry/SmoothSegmentedFunction.h"

#endif
