// An RBDL 3.3-style program using the muscle add-on as RBDL documents it;
// it must compile against Sinew unchanged. ctest checks its last line.
#include <rbdl/addons/muscle/muscle.h>
#include <rbdl/rbdl.h>

#include <cmath>
#include <iostream>
#include <vector>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;
using namespace RigidBodyDynamics::Addons::Muscle;
using namespace RigidBodyDynamics::Addons::Geometry;

int main() {
  SubjectInformation subjectInfo;
  subjectInfo.gender = GenderSet::Male;
  subjectInfo.ageGroup = AgeGroupSet::Young18To25;
  subjectInfo.heightInMeters = 1.732;
  subjectInfo.massInKg = 69.0;

  Millard2016TorqueMuscle hipExt(DataSet::Gymnast, subjectInfo, Gymnast::HipExtension, 0.0, 1.0,
                                 1.0, "hipExt");
  Millard2016TorqueMuscle kneeExt(DataSet::Anderson2007, subjectInfo, Anderson2007::KneeExtension,
                                  0.0, 1.0, -1.0, "kneeExt");
  double tau = hipExt.calcJointTorque(M_PI / 3.0, 0.1, 0.77);
  TorqueMuscleInfo tmi;
  hipExt.calcTorqueMuscleInfo(M_PI / 3.0, 0.1, 0.77, tmi);
  TorqueMuscleSummary tms;
  hipExt.calcActivation(M_PI / 3.0, 0.1, tau, tms);
  hipExt.setPassiveTorqueScale(0.5);
  hipExt.setNormalizedDampingCoefficient(0.05);
  hipExt.setActiveTorqueAngleCurveBlendingVariable(0.0);
  const SmoothSegmentedFunction& tv = hipExt.getTorqueAngularVelocityCurve();
  double tvAtHalf = tv.calcValue(0.5);
  double slope = tv.calcDerivative(0.5, 1);
  SmoothSegmentedFunction curve;
  TorqueMuscleFunctionFactory::createGaussianShapedActiveTorqueAngleCurve(1.0, 0.5, "gauss", curve);
  double peak = curve.calcValue(1.0);
  double kneeTau = kneeExt.calcJointTorque(1.0, 0.0, 1.0);
  // RBDL's fitting code indexes the second derivatives after calcTorqueMuscleInfo.
  double d2t_ds2 = tmi.fittingInfo[13];
  // The line-type muscle curves and the CSV helpers, as RBDL's documentation calls them.
  SmoothSegmentedFunction fiberfalCurve = SmoothSegmentedFunction();
  MuscleFunctionFactory::createFiberActiveForceLengthCurve(0.5, 0.75, 1, 1.5, 0.1, 0.75, 0.9,
                                                           "test", fiberfalCurve);
  SmoothSegmentedFunction tendonCurve;
  MuscleFunctionFactory::createTendonForceLengthCurve(0.04, 42.79679348815859, 1.0 / 3.0, 0.75,
                                                      "test", tendonCurve);
  std::vector<std::vector<double> > table(1, std::vector<double>(2));
  table[0][0] = fiberfalCurve.calcValue(1.0);
  table[0][1] = tendonCurve.calcValue(1.04);
  printMatrixToFile(table, "fal,fse", "rbdl_compat_muscle_curves.csv");
  std::vector<std::vector<double> > back = readMatrixFromFile("rbdl_compat_muscle_curves.csv", 1);
  std::cout << "hip " << tau << " N m, activation " << tms.activation << ", dtau/dq "
            << tmi.DjointTorque_DjointAngle << ", knee " << kneeTau << std::endl;
  bool ok = std::fabs(tau - 132.0685) < 1e-3 && std::fabs(tms.activation - 0.77) < 1e-9 &&
            std::fabs(peak - 1.0) < 1e-12 && std::isfinite(tvAtHalf + slope) && kneeTau < 0. &&
            std::isfinite(d2t_ds2) && back.size() == 1 && std::fabs(back[0][0] - 1.0) < 1e-12 &&
            std::fabs(back[0][1] - 1.0) < 1e-9;
  if (!ok) return 1;
  std::cout << "rbdl-compat-muscle: ok" << std::endl;
  return 0;
}
