// RBDL 3.3 program including only <rbdl/Model.h>: building a model and
// reading and changing it through RBDL's members and methods.
#include <rbdl/Model.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  Model model;
  Body link(1., Vector3d(0., -0.5, 0.), Vector3d(0.1, 0.1, 0.1));
  unsigned int upper = model.AddBody(0, Xtrans(Vector3d(0., 0., 0.)),
                                     Joint(JointTypeRevolute, Vector3d(0., 0., 1.)), link, "upper");
  unsigned int lower =
      model.AppendBody(Xtrans(Vector3d(0., -1., 0.)), Joint(JointTypeRevoluteZ), link, "lower");
  unsigned int tool =
      model.AddBody(lower, Xtrans(Vector3d(0., -1., 0.)), Joint(JointTypeFixed),
                    Body(0.2, Vector3d(0., 0., 0.), Vector3d(0.01, 0.01, 0.01)), "tool");
  unsigned int ball = model.AddBodySphericalJoint(upper, Xtrans(Vector3d(0.1, 0., 0.)),
                                                  Joint(JointTypeSpherical), link, "ball");
  VectorNd Q = VectorNd::Zero(model.q_size);
  Quaternion q = Quaternion::fromAxisAngle(Vector3d(1., 0., 0.), 0.3);
  model.SetQuaternion(ball, q, Q);
  Quaternion back = model.GetQuaternion(ball, Q);
  model.SetBodyMass(lower, 2.);
  model.SetBodyCenterOfMass(lower, Vector3d(0., -0.4, 0.));
  model.SetBodyInertia(lower, Matrix3d::Identity() * 0.2);
  model.SetBodyInertialParameters(upper, 1.5, Matrix3d::Identity() * 0.1, Vector3d(0., -0.5, 0.));
  model.SetJointFrame(lower, Xtrans(Vector3d(0., -1.1, 0.)));
  SpatialTransform frame = model.GetJointFrame(lower);
  if (model.GetBodyId("lower") != lower || model.GetBodyName(tool) != "tool" ||
      !model.IsFixedBodyId(tool) || !model.IsBodyId(lower) ||
      model.GetParentBodyId(tool) != lower ||
      model.GetBodyId("no such body") != std::numeric_limits<unsigned int>::max() ||
      model.dof_count != 5 || model.q_size != 6 || model.qdot_size != 5 ||
      model.mBodies[lower].mMass != 2. || (back - q).norm() > 1e-12 ||
      std::abs(frame.r[1] + 1.1) > 1e-12 || model.mFixedBodies.size() != 1 ||
      model.lambda[lower] != upper || model.gravity[1] != -9.81 ||
      tool < model.fixed_body_discriminator || model.mJoints[ball].mJointType != JointTypeSpherical)
    return 1;
  std::cout << "rbdl/Model.h: ok" << std::endl;
  return 0;
}
