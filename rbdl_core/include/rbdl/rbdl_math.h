/// @file
/// RBDL's math umbrella header: the vector and matrix types, spatial algebra
/// and quaternions of namespace RigidBodyDynamics::Math.
#ifndef RBDL_MATH_H
#define RBDL_MATH_H

#include "rbdl/rbdl_config.h"
#include "rbdl/rbdl_eigenmath.h"
#include "rbdl/SpatialAlgebraOperators.h"
#include "rbdl/Quaternion.h"

#endif
