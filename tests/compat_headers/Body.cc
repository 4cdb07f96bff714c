// RBDL 3.3 program including only <rbdl/Body.h>: bodies, joined and
// separated as RBDL merges fixed bodies (b's origin sits at x = -1 in a's
// frame, so the joined centre of mass is at a's origin).
#include <rbdl/Body.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  Body a(1., Vector3d(1., 0., 0.), Vector3d(1., 1., 1.));
  Body b(1., Vector3d(0., 0., 0.), Matrix3d(1., 0., 0., 0., 1., 0., 0., 0., 1.));
  Body joined = a;
  joined.Join(Xtrans(Vector3d(-1., 0., 0.)), b);
  Body separated = joined;
  separated.Separate(Xtrans(Vector3d(-1., 0., 0.)), b);
  Matrix3d I = Body::TransformInertiaToBodyFrame(Matrix3d::Identity(), Xrotz(0.5).E);
  FixedBody fixed = FixedBody::CreateFromBody(a);
  fixed.mMovableParent = 1;
  fixed.mParentTransform = Xtrans(Vector3d(0., 1., 0.));
  fixed.mBaseTransform = SpatialTransform();
  Body back = fixed.ToBody();
  Body empty;
  if (joined.mMass != 2. || joined.mCenterOfMass.norm() > 1e-12 ||
      std::abs(separated.mMass - 1.) > 1e-12 || (separated.mInertia - a.mInertia).norm() > 1e-12 ||
      (I - Matrix3d::Identity()).norm() > 1e-12 || back.mMass != 1. || empty.mMass != 0. ||
      empty.mIsVirtual)
    return 1;
  std::cout << "rbdl/Body.h: ok" << std::endl;
  return 0;
}
