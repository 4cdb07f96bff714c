// RBDL 3.3 program including only
// <rbdl/addons/muscle/Millard2016TorqueMuscle.h>.
#include <rbdl/addons/muscle/Millard2016TorqueMuscle.h>

#include <cmath>
#include <iostream>

using namespace RigidBodyDynamics::Addons::Muscle;

int main() {
  SubjectInformation subject;
  subject.gender = GenderSet::Female;
  subject.ageGroup = AgeGroupSet::Young18To25;
  subject.heightInMeters = 1.65;
  subject.massInKg = 60.;
  Millard2016TorqueMuscle knee(DataSet::Anderson2007, subject, Anderson2007::KneeExtension, 0., 1.,
                               1., "kneeExtensor");
  const double angle = knee.getJointAngleAtMaximumActiveIsometricTorque();
  const double tau = knee.calcJointTorque(angle, 0., 1.);
  TorqueMuscleInfo info;
  knee.calcTorqueMuscleInfo(angle, 0., 1., info);
  TorqueMuscleSummary summary;
  knee.calcActivation(angle, 0., tau, summary);
  std::cout << Anderson2007::JointTorqueNames[Anderson2007::KneeExtension] << " " << knee.getName()
            << " " << tau << " N m" << std::endl;
  // Full activation at the peak angle, isometric: t_A = 1, and the torque
  // asks for activation 1 back.
  if (std::abs(info.jointTorque - tau) > 1e-9 || knee.getJointTorqueSign() != 1. ||
      std::abs(info.fiberActiveTorqueAngleMultiplier - 1.) > 1e-6 ||
      std::abs(summary.activation - 1.) > 1e-9 || tau <= 0. ||
      tau >
          knee.getMaximumActiveIsometricTorque() * (1. + info.fiberPassiveTorqueAngleMultiplier) ||
      info.fittingInfo.size() == 0)
    return 1;
  std::cout << "rbdl/addons/muscle/Millard2016TorqueMuscle.h: ok" << std::endl;
  return 0;
}
