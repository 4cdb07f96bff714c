// Writes a Model as URDF, so the lift models can be read by other tools (and
// back through Sinew's URDF reader, which the tests use as a cross-check).
#ifndef SINEW_LIFT_URDF_WRITER_H
#define SINEW_LIFT_URDF_WRITER_H

#include <rbdl/rbdl.h>

#include <string>

namespace sinew {
namespace lift {

/// URDF text of `model`: one link per body (virtual bodies of multi-DoF
/// joints become mass-less links named "<body>_dof<k>"), one revolute,
/// prismatic or continuous joint per degree of freedom, fixed joints for fixed
/// bodies, and a mass-less root link named "world". Joint limits are omitted
/// (joints are written as "continuous" / unlimited "prismatic" with wide limits).
/// Throws RBDLMissingImplementationError for joint types URDF cannot express
/// (spherical, Euler, floating, custom, helical).
std::string modelToUrdf(const RigidBodyDynamics::Model& model, const std::string& robot_name);

/// modelToUrdf into a file (written to a temporary name, then renamed).
/// Throws RBDLInvalidFileError when the file cannot be written.
void writeUrdf(const RigidBodyDynamics::Model& model, const std::string& robot_name,
               const std::string& path);

}  // namespace lift
}  // namespace sinew

#endif
