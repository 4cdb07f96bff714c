// RBDL 3.3 program including only <rbdl/Constraint_Loop.h>: a loop
// constraint object used directly, with its scratch memory sized by hand.
#include <rbdl/Constraint_Loop.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  Model model;
  Body link(1., Vector3d(0.5, 0., 0.), Vector3d(0.1, 0.1, 0.1));
  unsigned int a = model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), link);
  unsigned int b = model.AddBody(0, Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeRevoluteZ), link);
  // Closes the two links' tips along x and y of the predecessor's frame.
  LoopConstraint loop(a, b, Xtrans(Vector3d(1., 0., 0.)), Xtrans(Vector3d(0., 0., 0.)),
                      SpatialVector(0., 0., 0., 1., 0., 0.), false, 0.1, "tips");
  loop.appendConstraintAxis(SpatialVector(0., 0., 0., 0., 1., 0.));
  loop.bind(model);
  const unsigned int n = model.qdot_size;
  ConstraintCache cache;
  cache.vecNZeros = VectorNd::Zero(n);
  cache.mat6NA = MatrixNd::Zero(6, n);
  cache.mat6NB = MatrixNd::Zero(6, n);
  VectorNd Q = VectorNd::Zero(n), QDot = VectorNd::Zero(n), err = VectorNd::Zero(2);
  MatrixNd G = MatrixNd::Zero(2, n);
  loop.calcConstraintJacobian(model, 0., Q, QDot, G, cache, true);
  loop.calcPositionError(model, 0., Q, err, cache, true);
  const std::vector<SpatialVector>& axes = loop.getConstraintAxes();
  // The tips meet at (1, 0, 0); turning a moves its tip along +y, b's origin does not move.
  if (err.norm() > 1e-12 || std::abs(G(1, 0) + 1.) > 1e-12 || std::abs(G(1, 1)) > 1e-12 ||
      axes.size() != 2 || loop.getConstraintType() != ConstraintTypeLoop ||
      loop.getBodyIds()[1] != b)
    return 1;
  std::cout << "rbdl/Constraint_Loop.h: ok" << std::endl;
  return 0;
}
