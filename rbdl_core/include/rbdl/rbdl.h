/// @file
/// Umbrella header of the core library, as RBDL 3.3's rbdl.h: math, errors,
/// logging, bodies, joints, the model, kinematics, dynamics, constraints and
/// the utilities.
#ifndef RBDL_H
#define RBDL_H

#include "rbdl/rbdl_math.h"
#include "rbdl/rbdl_mathutils.h"
#include "rbdl/rbdl_errors.h"
#include "rbdl/Logging.h"
#include "rbdl/Body.h"
#include "rbdl/Model.h"
#include "rbdl/Dynamics.h"
#include "rbdl/Derivatives.h"
#include "rbdl/Joint.h"
#include "rbdl/Kinematics.h"
#include "rbdl/Constraints.h"
#include "rbdl/rbdl_utils.h"
#include "rbdl/InstructionSet.h"

/// RBDL_API_VERSION of the compiled library, (major << 16) + (minor << 8) + patch.
RBDL_DLLAPI int rbdl_get_api_version();
/// Checks that the headers used (version `version`, pass RBDL_API_VERSION)
/// match the library: throws Errors::RBDLError on a major-version mismatch and
/// warns on standard error on a minor one.
RBDL_DLLAPI void rbdl_check_api_version(int version);
/// Prints the API version and build information to stdout.
RBDL_DLLAPI void rbdl_print_version();

#endif
