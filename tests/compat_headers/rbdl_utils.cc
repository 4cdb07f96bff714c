// RBDL 3.3 program including only <rbdl/rbdl_utils.h>.
#include <rbdl/rbdl_utils.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  Model model;
  model.gravity = Vector3d(0., 0., -9.81);
  model.AddBody(0, Xtrans(Vector3d(0., 0., 1.)), Joint(JointTypeRevoluteZ),
                Body(2., Vector3d(1., 0., 0.), Vector3d(0.1, 0.1, 0.1)), "arm");
  VectorNd q = VectorNd::Zero(1), qdot = VectorNd::Ones(1), qddot = VectorNd::Zero(1);
  double mass;
  Vector3d com, com_velocity, com_acceleration, angular_momentum, change_of_angular_momentum;
  Utils::CalcCenterOfMass(model, q, qdot, &qddot, mass, com, &com_velocity, &com_acceleration,
                          &angular_momentum, &change_of_angular_momentum);
  Vector3d zmp;
  Utils::CalcZeroMomentPoint(model, q, qdot, qddot, &zmp);
  const double potential = Utils::CalcPotentialEnergy(model, q);
  const double kinetic = Utils::CalcKineticEnergy(model, q, qdot);
  std::cout << Utils::GetModelHierarchy(model) << Utils::GetModelDOFOverview(model)
            << Utils::GetNamedBodyOriginsOverview(model);
  // Mass 2 kg at (1, 0, 1) m, turning at 1 rad/s about z: 2 * 9.81 * 1 J,
  // 0.5 * (0.1 + 2 * 1^2) J, and 0.1 kg m^2/s about the centre of mass (RBDL's point).
  if (mass != 2. || (com - Vector3d(1., 0., 1.)).norm() > 1e-12 ||
      std::abs(potential - 2. * 9.81) > 1e-12 || std::abs(kinetic - 0.5 * 2.1) > 1e-12 ||
      std::abs(angular_momentum[2] - 0.1) > 1e-12 || !zmp.allFinite())
    return 1;
  std::cout << "rbdl/rbdl_utils.h: ok" << std::endl;
  return 0;
}
