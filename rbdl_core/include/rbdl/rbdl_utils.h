/// @file
/// Model overviews and whole-body quantities (RBDL 3.3 rbdl_utils.h).
#ifndef RBDL_UTILS_H
#define RBDL_UTILS_H

#include <string>

#include "rbdl/rbdl_math.h"
#include "rbdl/Model.h"

namespace RigidBodyDynamics {
namespace Utils {

/// Indented body tree with the degrees of freedom of each joint.
RBDL_DLLAPI std::string GetModelHierarchy(const Model& model);
/// One line per degree of freedom: q index, body name, axis.
RBDL_DLLAPI std::string GetModelDOFOverview(const Model& model);
/// Base-coordinate origin of every named body at q = 0.
RBDL_DLLAPI std::string GetNamedBodyOriginsOverview(Model& model);

/// Total mass (kg), centre of mass (m, base coordinates) and, where the
/// pointers are not NULL, its velocity, its acceleration (needs qddot), the
/// angular momentum about the centre of mass (kg m^2/s, base coordinates) and
/// its rate of change (needs qddot).
RBDL_DLLAPI void CalcCenterOfMass(Model& model, const Math::VectorNd& q, const Math::VectorNd& qdot,
                                  const Math::VectorNd* qddot, double& mass, Math::Vector3d& com,
                                  Math::Vector3d* com_velocity = NULL,
                                  Math::Vector3d* com_acceleration = NULL,
                                  Math::Vector3d* angular_momentum = NULL,
                                  Math::Vector3d* change_of_angular_momentum = NULL,
                                  bool update_kinematics = true);

/// Zero-moment point on the plane through `point` with unit `normal` (base
/// coordinates): the point where the gravito-inertial moment has no
/// component in the plane.
RBDL_DLLAPI void CalcZeroMomentPoint(Model& model, const Math::VectorNd& q,
                                     const Math::VectorNd& qdot, const Math::VectorNd& qddot,
                                     Math::Vector3d* zmp,
                                     const Math::Vector3d& normal = Math::Vector3d(0., 0., 1.),
                                     const Math::Vector3d& point = Math::Vector3d(0., 0., 0.),
                                     bool update_kinematics = true);

/// Potential energy (J) in the model's gravity field, zero at the base origin.
RBDL_DLLAPI double CalcPotentialEnergy(Model& model, const Math::VectorNd& q,
                                       bool update_kinematics = true);
/// Kinetic energy (J).
RBDL_DLLAPI double CalcKineticEnergy(Model& model, const Math::VectorNd& q,
                                     const Math::VectorNd& qdot, bool update_kinematics = true);

}  // namespace Utils
}  // namespace RigidBodyDynamics

#endif
