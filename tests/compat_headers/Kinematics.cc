// RBDL 3.3 program including only <rbdl/Kinematics.h>: point kinematics,
// Jacobians and both inverse-kinematics interfaces with RBDL's defaults.
#include <rbdl/Kinematics.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  Model model;
  Body link(1., Vector3d(0.5, 0., 0.), Vector3d(0.1, 0.1, 0.1));
  unsigned int a = model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), link, "a");
  unsigned int b =
      model.AddBody(a, Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeRevoluteZ), link, "b");
  VectorNd Q = VectorNd::Zero(2), QDot = VectorNd::Ones(2), QDDot = VectorNd::Zero(2);
  Q[1] = 0.5;
  UpdateKinematics(model, Q, QDot, QDDot);
  UpdateKinematicsCustom(model, &Q, &QDot, NULL);
  const Vector3d tip(1., 0., 0.);
  Vector3d p = CalcBodyToBaseCoordinates(model, Q, b, tip, false);
  Vector3d local = CalcBaseToBodyCoordinates(model, Q, b, p);
  Matrix3d E = CalcBodyWorldOrientation(model, Q, b);
  MatrixNd G = MatrixNd::Zero(3, 2), G6 = MatrixNd::Zero(6, 2), GB = MatrixNd::Zero(6, 2);
  CalcPointJacobian(model, Q, b, tip, G);
  CalcPointJacobian6D(model, Q, b, tip, G6);
  CalcBodySpatialJacobian(model, Q, b, GB);
  Vector3d v = CalcPointVelocity(model, Q, QDot, b, tip);
  SpatialVector v6 = CalcPointVelocity6D(model, Q, QDot, b, tip);
  Vector3d acc = CalcPointAcceleration(model, Q, QDot, QDDot, b, tip);
  SpatialVector acc6 = CalcPointAcceleration6D(model, Q, QDot, QDDot, b, tip);
  Vector3d omega = CalcAngularVelocityfromMatrix(Matrix3d::Identity());

  std::vector<unsigned int> ids(1, b);
  std::vector<Vector3d> points(1, tip), targets(1, Vector3d(1.5, 1., 0.));
  VectorNd Qres(2);
  bool reached = InverseKinematics(model, Q, ids, points, targets, Qres);
  InverseKinematicsConstraintSet cs;
  cs.AddPointConstraint(b, tip, Vector3d(1.5, 1., 0.));
  cs.AddOrientationConstraint(a, Matrix3d::Identity());
  cs.ClearConstraints();
  cs.AddPointConstraintXY(b, tip, Vector3d(1.5, 1., 0.));
  VectorNd Qcs(2);
  bool reached_cs = InverseKinematics(model, Q, cs, Qcs);
  Vector3d reached_point = CalcBodyToBaseCoordinates(model, Qres, b, tip);
  if ((local - tip).norm() > 1e-12 || (G * QDot - v).norm() > 1e-12 ||
      (G6 * QDot - v6).norm() > 1e-12 || GB.norm() == 0. || !acc.allFinite() || !acc6.allFinite() ||
      omega.norm() > 1e-12 || std::abs(E.determinant() - 1.) > 1e-12 || !reached || !reached_cs ||
      (reached_point - targets[0]).norm() > 1e-6 || cs.num_constraints != 2)
    return 1;
  std::cout << "rbdl/Kinematics.h: ok" << std::endl;
  return 0;
}
