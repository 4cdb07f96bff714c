// RBDL 3.3 program including only <rbdl/Constraint_Contact.h>: a contact
// constraint object used directly, with its scratch memory sized by hand.
#include <rbdl/Constraint_Contact.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  Model model;
  unsigned int slider = model.AddBody(0, SpatialTransform(), Joint(JointTypeTranslationXYZ),
                                      Body(1., Vector3d(0., 0., 0.), Vector3d(0.1, 0.1, 0.1)));
  ContactConstraint contact(slider, Vector3d(0., 0., -0.1), Vector3d(0., 0., 1.), "foot");
  contact.appendNormalVector(Vector3d(1., 0., 0.));
  contact.bind(model);
  const unsigned int n = model.qdot_size;
  ConstraintCache cache;
  cache.vecNZeros = VectorNd::Zero(n);
  cache.mat3NA = MatrixNd::Zero(3, n);
  VectorNd Q = VectorNd::Zero(n), QDot = VectorNd::Zero(n), QDDot = VectorNd::Zero(n);
  QDDot[2] = 2.;
  MatrixNd G = MatrixNd::Zero(2, n);
  contact.calcConstraintJacobian(model, 0., Q, QDot, G, cache, true);
  Vector3d a;
  contact.calcPointAccelerations(model, Q, QDot, QDDot, a, true);
  const std::vector<Vector3d>& normals = contact.getConstraintNormalVectors();
  // The point moves with the translation joint: G picks z, then x.
  if (G(0, 2) != 1. || G(1, 0) != 1. || std::abs(a[2] - 2.) > 1e-12 || normals.size() != 2 ||
      contact.getConstraintSize() != 2 || contact.getConstraintType() != ConstraintTypeContact)
    return 1;
  std::cout << "rbdl/Constraint_Contact.h: ok" << std::endl;
  return 0;
}
