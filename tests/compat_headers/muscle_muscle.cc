// RBDL 3.3 program including only <rbdl/addons/muscle/muscle.h>, the muscle
// add-on's umbrella header.
#include <rbdl/addons/muscle/muscle.h>

#include <cmath>
#include <iostream>

using namespace RigidBodyDynamics::Addons::Geometry;
using namespace RigidBodyDynamics::Addons::Muscle;

int main() {
  SubjectInformation subject;
  subject.gender = GenderSet::Male;
  subject.ageGroup = AgeGroupSet::Young18To25;
  subject.heightInMeters = 1.732;
  subject.massInKg = 69.;
  Millard2016TorqueMuscle hip(DataSet::Gymnast, subject, Gymnast::HipExtension, 0., 1., 1., "hip");
  SmoothSegmentedFunction fse;
  MuscleFunctionFactory::createTendonForceLengthCurve(0.049, 28.1, 0.67, 0.5, "fse", fse);
  SmoothSegmentedFunction tv;
  TorqueMuscleFunctionFactory::createTorqueVelocityCurve(1.1, 0.3, "tv", tv);
  std::vector<std::vector<double> > row(
      1, std::vector<double>(1, hip.calcJointTorque(M_PI / 3., 0.1, 0.77)));
  printMatrixToFile(row, "tau", "compat_header_muscle.csv");
  // The value tests/muscle/rbdl_compat_muscle.cc checks for the same muscle.
  if (std::abs(row[0][0] - 132.0685) > 1e-3 || std::abs(tv.calcValue(0.) - 1.) > 1e-9 ||
      std::abs(fse.calcValue(1.049) - 1.) > 1e-9)
    return 1;
  std::cout << "rbdl/addons/muscle/muscle.h: ok" << std::endl;
  return 0;
}
