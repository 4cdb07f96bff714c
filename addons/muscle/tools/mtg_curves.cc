// mtg-curves: writes every curve of a torque-muscle dataset row as CSV.
//   mtg-curves --joint HipExtension [--dataset Gymnast|Anderson2007]
//              [--gender Male|Female] [--age Young18To25|Middle55To65|SeniorOver65]
//              [--mass 81.7] [--height 1.72] [--passive-scale S] [--out DIR]
//              [--help] [--version]
// Files (fiber coordinates, rad, rad/s, N m): <joint>_torque_angle.csv,
// <joint>_torque_velocity.csv and <joint>_{active,passive,velocity}_curve.csv
// (x, y, dy/dx, d2y/dx2). Plot them with plot_mtg.py.
#include <rbdl/addons/muscle/muscle.h>
#include <rbdl/rbdl_errors.h>

#include "sinew_cli.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Addons::Muscle;

namespace {

/// The names of an RBDL enumeration set (GenderSet::names ...) as a list.
std::vector<std::string> namesOf(const char* const* names, int count) {
  return std::vector<std::string>(names, names + count);
}

/// The index of `value` in `names` (checked by the option's validator).
int indexOf(const char* const* names, int count, const std::string& value) {
  for (int k = 0; k < count; ++k)
    if (value == names[k]) return k;
  throw Errors::RBDLInvalidParameterError("expected one of the names, got '" + value + "'");
}

}  // namespace

int main(int argc, char** argv) {
  std::string joint, dataset = "Gymnast", gender = "Male", age = "Young18To25", out = ".";
  double mass = 81.7, height = 1.72, passive_scale = -1.;
  CLI::App app("Writes every curve of a torque-muscle dataset row as CSV (plot with plot_mtg.py).",
               "mtg-curves");
  sinew::cli::addCommonOptions(app);
  app.add_option("--joint", joint, "the joint torque direction, e.g. HipExtension")
      ->required()
      ->check(sinew::cli::oneOf(namesOf(JointTorqueSet::names, JointTorqueSet::Last)));
  app.add_option("--dataset", dataset, "Gymnast or Anderson2007 (default Gymnast)")
      ->check(sinew::cli::oneOf(namesOf(DataSet::names, DataSet::Last)));
  app.add_option("--gender", gender, "Male or Female (default Male)")
      ->check(sinew::cli::oneOf(namesOf(GenderSet::names, GenderSet::Last)));
  app.add_option("--age", age, "Young18To25, Middle55To65 or SeniorOver65 (default Young18To25)")
      ->check(sinew::cli::oneOf(namesOf(AgeGroupSet::names, AgeGroupSet::Last)));
  app.add_option("--mass", mass, "subject mass, kg")
      ->check(sinew::cli::positiveNumber())
      ->capture_default_str();
  app.add_option("--height", height, "subject height, m")
      ->check(sinew::cli::positiveNumber())
      ->capture_default_str();
  app.add_option("--passive-scale", passive_scale,
                 "scale of the passive curve in the *_scaled column (default: unscaled)")
      ->check(sinew::cli::nonNegativeNumber());
  app.add_option("--out", out, "folder of the CSV files (default .)");
  if (const int status = sinew::cli::parse(app, argc, argv); status >= 0) return status;
  try {
    SubjectInformation subject;
    subject.gender =
        static_cast<GenderSet::item>(indexOf(GenderSet::names, GenderSet::Last, gender));
    subject.ageGroup =
        static_cast<AgeGroupSet::item>(indexOf(AgeGroupSet::names, AgeGroupSet::Last, age));
    subject.massInKg = mass;
    subject.heightInMeters = height;
    const int data = indexOf(DataSet::names, DataSet::Last, dataset);
    const int entry = indexOf(JointTorqueSet::names, JointTorqueSet::Last, joint);
    Millard2016TorqueMuscle muscle(static_cast<DataSet::item>(data), subject, entry, 0., 1., 1.,
                                   joint);
    Millard2016TorqueMuscle scaled = muscle;
    if (passive_scale >= 0.) scaled.setPassiveTorqueScale(passive_scale);
    const std::string prefix = out + "/" + joint;
    muscle.getActiveTorqueAngleCurve().printCurveToCSVFile(out, joint + "_active_curve", -3.5, 3.5);
    muscle.getPassiveTorqueAngleCurve().printCurveToCSVFile(out, joint + "_passive_curve", -3.5,
                                                            3.5);
    muscle.getTorqueAngularVelocityCurve().printCurveToCSVFile(out, joint + "_velocity_curve", -1.5,
                                                               1.5);
    std::ofstream angle_csv(prefix + "_torque_angle.csv"),
        velocity_csv(prefix + "_torque_velocity.csv");
    if (!angle_csv || !velocity_csv)
      throw Errors::RBDLInvalidFileError("mtg-curves: cannot write into '" + out + "'");
    angle_csv << "fiber_angle_rad,active_multiplier,passive_multiplier,active_torque_Nm,"
                 "passive_torque_Nm,passive_torque_scaled_Nm\n";
    for (int k = 0; k <= 400; ++k) {
      const double theta = -3.0 + 6.0 * k / 400.;
      TorqueMuscleInfo info, info_scaled;
      muscle.calcTorqueMuscleInfo(theta, 0., 1., info);
      scaled.calcTorqueMuscleInfo(theta, 0., 1., info_scaled);
      angle_csv << theta << "," << info.fiberActiveTorqueAngleMultiplier << ","
                << info.fiberPassiveTorqueAngleMultiplier << "," << info.fiberActiveTorque << ","
                << info.fiberPassiveTorque << "," << info_scaled.fiberPassiveTorque << "\n";
    }
    velocity_csv << "normalized_velocity,velocity_multiplier,fiber_velocity_rad_s,torque_Nm\n";
    const double omega_max = std::fabs(muscle.getMaximumConcentricJointAngularVelocity());
    const double theta_peak = muscle.getJointAngleAtMaximumActiveIsometricTorque();
    for (int k = 0; k <= 200; ++k) {
      const double w = -1.2 + 2.4 * k / 200.;
      TorqueMuscleInfo info;
      muscle.calcTorqueMuscleInfo(theta_peak, w * omega_max, 1., info);
      velocity_csv << w << "," << info.fiberTorqueAngularVelocityMultiplier << "," << w * omega_max
                   << "," << info.fiberActiveTorque << "\n";
    }
    std::cout << "mtg-curves: " << dataset << " " << joint << ": tau_iso "
              << muscle.getMaximumActiveIsometricTorque() << " N m, omega_max " << omega_max
              << " rad/s; wrote " << prefix << "_{torque_angle,torque_velocity,active_curve,"
              << "passive_curve,velocity_curve}.csv" << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "mtg-curves: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
