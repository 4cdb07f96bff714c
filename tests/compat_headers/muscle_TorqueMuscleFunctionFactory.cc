// RBDL 3.3 program including only
// <rbdl/addons/muscle/TorqueMuscleFunctionFactory.h>.
#include <rbdl/addons/muscle/TorqueMuscleFunctionFactory.h>

#include <cmath>
#include <iostream>

using namespace RigidBodyDynamics::Addons::Geometry;
using namespace RigidBodyDynamics::Addons::Muscle;

int main() {
  SmoothSegmentedFunction tv, tp, ta, gaussian, tendon, damping;
  TorqueMuscleFunctionFactory::createTorqueVelocityCurve(1.1, 0.3, "tv", tv);
  TorqueMuscleFunctionFactory::createPassiveTorqueAngleCurve(0.5, 1.5, "tp", tp);
  TorqueMuscleFunctionFactory::createAnderson2007ActiveTorqueAngleCurve(1.0, 0.5, "ta", ta);
  TorqueMuscleFunctionFactory::createGaussianShapedActiveTorqueAngleCurve(1.0, 0.5, "g", gaussian);
  TorqueMuscleFunctionFactory::createTendonTorqueAngleCurve(0.1, "tendon", tendon);
  TorqueMuscleFunctionFactory::createDampingBlendingCurve(-1.0, "damping", damping);
  // Isometric: 1; about 0.3 at half the maximum concentric velocity; 1 at
  // angleAtOneNormTorque; the Gaussian peaks at 1.
  if (std::abs(tv.calcValue(0.) - 1.) > 1e-9 || std::abs(tv.calcValue(0.5) - 0.3) > 1e-3 ||
      std::abs(tp.calcValue(1.5) - 1.) > 1e-9 || tp.calcValue(0.) != 0. ||
      std::abs(gaussian.calcValue(1.) - 1.) > 1e-9 || std::abs(tendon.calcValue(0.1) - 1.) > 1e-9 ||
      !std::isfinite(ta.calcValue(1.) + damping.calcValue(-0.5)))
    return 1;
  std::cout << "rbdl/addons/muscle/TorqueMuscleFunctionFactory.h: ok" << std::endl;
  return 0;
}
