// RBDL 3.3 program including only <rbdl/Dynamics.h>: the six dynamics
// functions with RBDL's default arguments, checked against each other.
#include <rbdl/Dynamics.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  Model model;
  Body link(1., Vector3d(0.5, 0., 0.), Vector3d(0.1, 0.1, 0.1));
  unsigned int a = model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), link);
  unsigned int b = model.AddBody(a, Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeRevoluteY), link);
  VectorNd Q(2), QDot(2), Tau(2), QDDot(2), QDDotLagrangian(2), QDDotMInv(2), TauBack(2), C(2);
  Q << 0.1, 0.2;
  QDot << 0.3, -0.4;
  Tau << 1., 2.;
  ForwardDynamics(model, Q, QDot, Tau, QDDot);
  InverseDynamics(model, Q, QDot, QDDot, TauBack);
  MatrixNd H = MatrixNd::Zero(2, 2);
  CompositeRigidBodyAlgorithm(model, Q, H);
  NonlinearEffects(model, Q, QDot, C);
  ForwardDynamicsLagrangian(model, Q, QDot, Tau, QDDotLagrangian);
  ForwardDynamicsLagrangian(model, Q, QDot, Tau, QDDotLagrangian, LinearSolverHouseholderQR);
  CalcMInvTimesTau(model, Q, Tau - C, QDDotMInv);
  std::vector<SpatialVector> f_ext(model.mBodies.size(), SpatialVector::Zero());
  f_ext[b] = SpatialVector(0., 0., 0., 0., 0., 1.);
  VectorNd QDDotExt(2);
  ForwardDynamics(model, Q, QDot, Tau, QDDotExt, &f_ext);
  if ((TauBack - Tau).norm() > 1e-10 || (H * QDDot + C - Tau).norm() > 1e-10 ||
      (QDDotLagrangian - QDDot).norm() > 1e-10 || (QDDotMInv - QDDot).norm() > 1e-10 ||
      (QDDotExt - QDDot).norm() == 0.)
    return 1;
  std::cout << "rbdl/Dynamics.h: ok" << std::endl;
  return 0;
}
