// The 12-DoF planar human of data/models/planar_human12.urdf, built by
// hand with AddBody (x forward, z up, rotations about y). Used by the
// benchmarks and as the independent reference for the URDF reader. Bodies
// are added in the order RBDL's reader uses for this file: depth first, with
// the children of a link ordered by joint name (urdfdom keeps joints sorted).
#ifndef SINEW_TEST_PLANAR_HUMAN12_H
#define SINEW_TEST_PLANAR_HUMAN12_H

#include <rbdl/rbdl.h>

namespace sinew_test {

inline RigidBodyDynamics::Model planarHuman12() {
  using namespace RigidBodyDynamics;
  using namespace RigidBodyDynamics::Math;
  struct Segment {
    const char* name;
    const char* parent;
    double joint_z;   // joint origin along z in the parent frame (m)
    double mass;      // kg
    Vector3d com;     // m
    double ixx, izz;  // kg m^2 (iyy = ixx)
  };
  const Segment segments[] = {
      {"pelvis", "pelvis_z", 0.0, 11.36, Vector3d(0., 0., 0.05), 0.010224, 0.018176},
      {"thigh", "pelvis", 0.0, 16.0, Vector3d(0., 0., -0.18247), 0.296424, 0.0256},
      {"shank", "thigh", -0.4214, 7.44, Vector3d(0., 0., -0.18321), 0.121483, 0.011904},
      {"foot", "shank", -0.42312, 2.32, Vector3d(0.08072, 0., -0.03354), 0.035778, 0.007156},
      {"abdomen", "pelvis", 0.10, 11.12, Vector3d(0., 0., 0.075), 0.022518, 0.017792},
      {"thorax", "abdomen", 0.15, 17.28, Vector3d(0., 0., 0.12), 0.093351, 0.027648},
      {"head", "thorax", 0.245, 6.48, Vector3d(0., 0., 0.15652), 0.056013, 0.010368},
      {"upper_arm", "thorax", 0.22, 4.48, Vector3d(0., 0., -0.13949), 0.047541, 0.007168},
      {"forearm", "upper_arm", -0.31992, 2.56, Vector3d(0., 0., -0.10798), 0.014821, 0.004096},
      {"hand", "forearm", -0.25112, 0.96, Vector3d(0., 0., -0.09399), 0.002922, 0.001536},
  };
  Model model;
  model.gravity = Vector3d(0., 0., -9.81);
  const Body massless(0., Vector3d::Zero(), Vector3d::Zero());
  const unsigned int x = model.AddBody(
      0, SpatialTransform(), Joint(SpatialVector(0, 0, 0, 1, 0, 0)), massless, "pelvis_x");
  model.AddBody(x, SpatialTransform(), Joint(SpatialVector(0, 0, 0, 0, 0, 1)), massless,
                "pelvis_z");
  for (const Segment& s : segments)
    model.AddBody(model.GetBodyId(s.parent), Xtrans(Vector3d(0., 0., s.joint_z)),
                  Joint(SpatialVector(0, 1, 0, 0, 0, 0)),
                  Body(s.mass, s.com, Matrix3d(s.ixx, 0., 0., 0., s.ixx, 0., 0., 0., s.izz)),
                  s.name);
  return model;
}

}  // namespace sinew_test

#endif
