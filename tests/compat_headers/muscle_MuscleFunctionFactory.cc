// RBDL 3.3 program including only <rbdl/addons/muscle/MuscleFunctionFactory.h>:
// each line-type muscle curve at a point its definition fixes.
#include <rbdl/addons/muscle/MuscleFunctionFactory.h>

#include <cmath>
#include <iostream>

using namespace RigidBodyDynamics::Addons::Geometry;
using namespace RigidBodyDynamics::Addons::Muscle;

int main() {
  SmoothSegmentedFunction fal, fv, fvInverse, fpen, fcospen, fcl, fpe, fse;
  MuscleFunctionFactory::createFiberActiveForceLengthCurve(0.5, 0.75, 1., 1.5, 0.1, 0.75, 0.9,
                                                           "fal", fal);
  MuscleFunctionFactory::createFiberForceVelocityCurve(1.8, 0.1, 0.15, 5., 0.1, 0.15, 0.75, 0.75,
                                                       "fv", fv);
  MuscleFunctionFactory::createFiberForceVelocityInverseCurve(1.8, 0.1, 0.15, 5., 0.1, 0.15, 0.75,
                                                              0.75, "fvInverse", fvInverse);
  MuscleFunctionFactory::createFiberCompressiveForcePennationCurve(80. * M_PI / 180., 10., 0.5,
                                                                   "fpen", fpen);
  MuscleFunctionFactory::createFiberCompressiveForceCosPennationCurve(0.1, -20., 0.5, "fcospen",
                                                                      fcospen);
  MuscleFunctionFactory::createFiberCompressiveForceLengthCurve(0.6, -20., 0.5, "fcl", fcl);
  MuscleFunctionFactory::createFiberForceLengthCurve(0., 0.7, 0.2, 2. / 0.7, 0.75, "fpe", fpe);
  MuscleFunctionFactory::createTendonForceLengthCurve(0.049, 28.1, 0.67, 0.5, "fse", fse);
  if (std::abs(fal.calcValue(1.) - 1.) > 1e-9 || std::abs(fv.calcValue(0.) - 1.) > 1e-9 ||
      std::abs(fvInverse.calcValue(1.)) > 1e-9 || std::abs(fpen.calcValue(M_PI / 2.) - 1.) > 1e-9 ||
      std::abs(fcospen.calcValue(0.) - 1.) > 1e-9 || std::abs(fcl.calcValue(0.) - 1.) > 1e-9 ||
      std::abs(fpe.calcValue(1.7) - 1.) > 1e-9 || std::abs(fse.calcValue(1.049) - 1.) > 1e-9 ||
      fse.calcValue(1.) != 0.)
    return 1;
  std::cout << "rbdl/addons/muscle/MuscleFunctionFactory.h: ok" << std::endl;
  return 0;
}
