// RBDL 3.3 program including only <rbdl/rbdl_math.h>: typedefs, spatial
// transforms, inertias and quaternions through RBDL's math umbrella header.
#include <rbdl/rbdl_math.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;

int main() {
  SpatialTransform X = Xrotz(0.5) * Xtrans(Vector3d(1., 0., 0.));
  SpatialVector v(0., 0., 1., 0., 0., 0.);
  SpatialVector back = X.inverse().apply(X.apply(v));
  SpatialRigidBodyInertia I = SpatialRigidBodyInertia::createFromMassComInertiaC(
      2., Vector3d(0., 1., 0.), Matrix3d::Identity());
  Quaternion q = Quaternion::fromAxisAngle(Vector3d(0., 0., 1.), 0.5);
  if ((back - v).norm() > 1e-12 || I.m != 2. || (q.toMatrix() - X.E).norm() > 1e-12) return 1;
  std::cout << X << "\n" << I.toMatrix() << "\nrbdl/rbdl_math.h: ok" << std::endl;
  return 0;
}
