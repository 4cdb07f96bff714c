// RBDL 3.3 program including only
// <rbdl/addons/muscle/TorqueMuscleFittingToolkit.h>: a hip extensor fitted
// to torques 60 % above its strength, then producing them at activation <= 1.
#include <rbdl/addons/muscle/TorqueMuscleFittingToolkit.h>

#include <cmath>
#include <iostream>

using namespace RigidBodyDynamics::Addons::Muscle;
using RigidBodyDynamics::Math::VectorNd;

int main() {
  SubjectInformation subject;
  subject.gender = GenderSet::Male;
  subject.ageGroup = AgeGroupSet::Young18To25;
  subject.heightInMeters = 1.80;
  subject.massInKg = 80.;
  Millard2016TorqueMuscle hip(DataSet::Gymnast, subject, Gymnast::HipExtension, 0., 1., 1., "hip");
  const int n = 20;
  VectorNd q(n), qd(n), tau(n);
  for (int j = 0; j < n; ++j) {
    q[j] = 0.2 + 1.6 * j / (n - 1);
    qd[j] = 2.0 * std::sin(0.3 * j);
    tau[j] = 1.6 * hip.calcJointTorque(q[j], qd[j], 1.0);
  }
  TorqueMuscleParameterFittingData fit;
  TorqueMuscleFittingToolkit::fitTorqueMuscleParameters(hip, q, qd, tau, 1.0, 3.0, fit);
  if (!fit.fittingConverged) return 1;
  hip.setFittedParameters(fit);
  for (int j = 0; j < n; ++j) {
    TorqueMuscleSummary summary;
    hip.calcActivation(q[j], qd[j], tau[j], summary);
    if (summary.activation > 1. + 1e-6) return 1;
  }
  std::cout << "rbdl/addons/muscle/TorqueMuscleFittingToolkit.h: ok" << std::endl;
  return 0;
}
