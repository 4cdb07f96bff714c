// RBDL 3.3 program including only <rbdl/Joint.h>: every way RBDL builds a
// joint, and a custom joint declared against the header.
#include <rbdl/Joint.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

// A custom joint as RBDL programs declare one; jcalc needs Model.h, so this
// program only constructs it.
struct ScrewJoint : public CustomJoint {
  ScrewJoint() {
    mDoFCount = 1;
    S = MatrixNd::Zero(6, 1);
    S(2, 0) = 1.;
    S(5, 0) = 0.1;
    d_u = MatrixNd::Zero(mDoFCount, 1);
  }
  void jcalc(Model&, unsigned int, const VectorNd&, const VectorNd&) override {}
  void jcalc_X_lambda_S(Model&, unsigned int, const VectorNd&) override {}
};

int main() {
  Joint undefined;
  Joint rx(JointTypeRevoluteX), fixed(JointTypeFixed), sph(JointTypeSpherical),
      zyx(JointTypeEulerZYX), floating(JointTypeFloatingBase), txyz(JointTypeTranslationXYZ);
  Joint revolute(JointTypeRevolute, Vector3d(0., 1., 0.));
  Joint prismatic(JointTypePrismatic, Vector3d(1., 0., 0.));
  Joint custom(JointTypeCustom, 1);
  Joint ry(SpatialVector(0., 1., 0., 0., 0., 0.));
  Joint slide(SpatialVector(0., 0., 0., 0., 0., 1.));
  Joint helical(SpatialVector(0., 0., 1., 0., 0., 0.1));
  Joint planar(SpatialVector(0., 0., 1., 0., 0., 0.), SpatialVector(0., 0., 0., 1., 0., 0.),
               SpatialVector(0., 0., 0., 0., 1., 0.));
  Joint copy = planar;
  SpatialVector axis(0., 0., 1., 0., 0., 0.);
  const bool valid = copy.validate_spatial_axis(axis);
  ScrewJoint screw;
  std::cout << JointMap[zyx.mJointType].name << " " << AxisMap[0] << std::endl;
  if (undefined.mJointType != JointTypeUndefined || rx.mDoFCount != 1 || fixed.mDoFCount != 0 ||
      sph.mDoFCount != 3 || zyx.mDoFCount != 3 || txyz.mDoFCount != 3 ||
      revolute.mJointType != JointTypeRevolute || prismatic.mJointType != JointTypePrismatic ||
      custom.mJointType != JointTypeCustom || ry.mJointType != JointTypeRevoluteY ||
      slide.mJointType != JointTypePrismatic || helical.mJointType != JointTypeHelical ||
      copy.mJointType != JointType3DoF || copy.mDoFCount != 3 || !valid || screw.mDoFCount != 1 ||
      floating.mJointType != JointTypeFloatingBase)
    return 1;
  std::cout << "rbdl/Joint.h: ok" << std::endl;
  return 0;
}
