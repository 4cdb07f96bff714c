// A user program of Sinew::core alone: one pendulum built with AddBody, its acceleration from
// the articulated-body algorithm compared with the closed form.
#include <rbdl/rbdl.h>

#include <cmath>
#include <cstdio>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  // Link of 1.3 kg, centre of mass 0.4 m along x from the joint, inertia about it (kg m^2).
  const double mass = 1.3, length = 0.4, inertia_z = 0.03, gravity = 9.81;
  Model model;  // gravity (0, -9.81, 0)
  model.AddBody(0, Xtrans(Vector3d::Zero()), Joint(JointTypeRevoluteZ),
                Body(mass, Vector3d(length, 0., 0.), Vector3d(0.01, 0.02, inertia_z)), "link");

  const double angle = 0.6, torque = 1.5;  // rad, N m
  VectorNd q = VectorNd::Constant(1, angle), qd = VectorNd::Constant(1, 2.0);
  VectorNd tau = VectorNd::Constant(1, torque), qdd = VectorNd::Zero(1);
  ForwardDynamics(model, q, qd, tau, qdd);

  // The centre of mass is at height length sin(q), so gravity's moment is m g length cos(q).
  const double expected =
      (torque - mass * gravity * length * std::cos(angle)) / (inertia_z + mass * length * length);
  const double error = std::fabs(qdd[0] - expected);
  std::printf("pendulum: ABA qdd %.12f rad/s^2, closed form %.12f, |difference| %.3g\n", qdd[0],
              expected, error);
  std::printf("core-only consumer: %s\n", error < 1e-12 ? "ok" : "MISMATCH");
  return error < 1e-12 ? 0 : 1;
}
