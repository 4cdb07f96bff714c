// RBDL 3.3 program including only <rbdl/Quaternion.h>.
#include <rbdl/Quaternion.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;

int main() {
  Quaternion a = Quaternion::fromZYXAngles(Vector3d(0.3, 0., 0.));
  Quaternion b = Quaternion::fromGLRotate(90., 0., 0., 1.);
  Quaternion half = a.slerp(0.5, b);
  Quaternion c = Quaternion::fromMatrix(b.toMatrix());
  c *= a.conjugate();
  Quaternion stepped = a.timeStep(Vector3d(0., 0., 1.), 0.1);
  Vector3d rotated = b.rotate(Vector3d(1., 0., 0.));
  Vector4d qdot = a.omegaToQDot(Vector3d(0., 0., 1.));
  Quaternion xyz = Quaternion::fromXYZAngles(Vector3d(0.1, 0.2, 0.3)) * 1.;
  Quaternion yxz = Quaternion::fromYXZAngles(Vector3d(0.1, 0.2, 0.3));
  if ((rotated - Vector3d(0., -1., 0.)).norm() > 1e-12 || std::abs(half.norm() - 1.) > 1e-12 ||
      std::abs(stepped.norm() - 1.) > 1e-12 || qdot.norm() == 0. || xyz.dot(yxz) > 1.)
    return 1;
  std::cout << "rbdl/Quaternion.h: ok" << std::endl;
  return 0;
}
