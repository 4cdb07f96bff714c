// Millard2016TorqueMuscle: RBDL's reference value, the Appendix D torques of
// the lifting model's 18 MTGs, the damping law, the activation inverse, the
// analytic derivatives and bad input.
#include "error_message.h"
#include <gtest/gtest.h>
#include <rbdl/addons/muscle/muscle.h>
#include <rbdl/rbdl_errors.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Addons::Muscle;
using RigidBodyDynamics::Math::VectorNd;

namespace {

SubjectInformation youngMale(double height = 1.732, double mass = 69.) {
  SubjectInformation subject;
  subject.gender = GenderSet::Male;
  subject.ageGroup = AgeGroupSet::Young18To25;
  subject.heightInMeters = height;
  subject.massInKg = mass;
  return subject;
}

TEST(Millard2016, RbdlReferenceValue) {
  Millard2016TorqueMuscle hip(DataSet::Gymnast, youngMale(), Gymnast::HipExtension, 0., 1., 1.,
                              "hip");
  TorqueMuscleInfo info;
  hip.calcTorqueMuscleInfo(M_PI / 3., 0.1, 0.77, info);
  EXPECT_NEAR(info.fiberActiveTorqueAngleMultiplier, 0.99999, 1e-5);
  EXPECT_NEAR(info.fiberPassiveTorqueAngleMultiplier, 0.024680, 1e-6);
  EXPECT_NEAR(info.fiberTorqueAngularVelocityMultiplier, 0.943931, 1e-6);
  EXPECT_NEAR(info.jointTorque, 132.0685, 1e-3);
  EXPECT_NEAR(info.DjointTorque_DjointAngle, 38.859, 1e-3);
  EXPECT_NEAR(info.DjointTorque_DjointAngularVelocity, -74.635, 1e-3);
  EXPECT_NEAR(hip.calcJointTorque(M_PI / 3., 0.1, 0.77), info.jointTorque, 1e-12);
}

/// The lifting model's MTGs (lift-model.md §5.2 and §5.5).
struct Mtg {
  std::string name;
  Millard2016TorqueMuscle muscle;
  double coordinate_factor;  // 2 for the lumbar MTGs (they see 2 q, 2 qdot)
};

Millard2016TorqueMuscle gymnast(int entry, double s_theta, double s_tau, double tau_o,
                                double omega_max, double s_p, const std::string& name) {
  Millard2016TorqueMuscle m(DataSet::Gymnast, youngMale(1.72, 81.7), entry, 0., s_theta, s_tau,
                            name);
  m.setMaximumActiveIsometricTorque(tau_o);
  m.setMaximumConcentricJointAngularVelocity(omega_max);
  m.setPassiveTorqueScale(s_p);
  return m;
}

std::map<std::string, Mtg> liftMtgs() {
  std::map<std::string, Mtg> mtgs;
  // Hip extensor: passive curve fitted on the single leg, omega_max x 1.5, tau_o x 1.2846 x 2.
  Millard2016TorqueMuscle hip(DataSet::Gymnast, youngMale(1.72, 81.7), Gymnast::HipExtension, 0.,
                              -1., 1., "hip extensor");
  hip.fitPassiveTorqueScale(-2.124, 0.8 * 74.24);
  hip.setMaximumConcentricJointAngularVelocity(1.5 * 9.02335);
  hip.setMaximumActiveIsometricTorque(175.746 * 1.284634044566721 * 2.);
  mtgs["hip extensor"] = {"hip extensor", hip, 1.};
  mtgs["hip flexor"] = {"", gymnast(Gymnast::HipFlexion, -1, -1, 314.586, 9.18043, 1, "hip flexor"),
                        1.};
  mtgs["knee extensor"] = {
      "", gymnast(Gymnast::KneeExtension, 1, -1, 571.238, 19.2161, 1, "knee ext"), 1.};
  mtgs["knee flexor"] = {"", gymnast(Gymnast::KneeFlexion, 1, 1, 197.5158, 16.633, 1, "knee flex"),
                         1.};
  mtgs["ankle extensor"] = {
      "", gymnast(Gymnast::AnkleExtension, -1, 1, 255.122, 11.7646, 1, "ankle ext"), 1.};
  mtgs["ankle flexor"] = {
      "", gymnast(Gymnast::AnkleFlexion, -1, -1, 88.6212, 17.2746, 1, "ankle flex"), 1.};
  mtgs["lumbar extensor"] = {
      "", gymnast(Gymnast::LumbarExtension, 1, -1, 687.864, 7.98695, 1, "lumbar ext"), 2.};
  mtgs["lumbar flexor"] = {
      "", gymnast(Gymnast::LumbarFlexion, 1, 1, 211.65, 19.2310, 1, "lumbar flex"), 2.};
  mtgs["neck extensor"] = {"", gymnast(Gymnast::HipExtension, 1, -1, 50, 9.02335, 0, "neck ext"),
                           1.};
  mtgs["shoulder extensor"] = {
      "", gymnast(Gymnast::ShoulderExtension, -1, 1, 254.802, 16.249, 1, "sh ext"), 1.};
  mtgs["shoulder flexor"] = {
      "", gymnast(Gymnast::ShoulderFlexion, -1, -1, 182.2776, 19.0764, 1, "sh flex"), 1.};
  mtgs["elbow extensor"] = {
      "", gymnast(Gymnast::ElbowExtension, -1, 1, 139.7456, 18.45, 1, "elbow ext"), 1.};
  mtgs["elbow flexor"] = {
      "", gymnast(Gymnast::ElbowFlexion, -1, -1, 202.768, 18.1, 0.025, "elbow flex"), 1.};
  mtgs["wrist ulnar deviator"] = {
      "", gymnast(Gymnast::WristUlnarDeviation, 1, 1, 62.8434, 18.02, 1, "ulnar"), 1.};
  mtgs["wrist radial deviator"] = {
      "", gymnast(Gymnast::WristRadialDeviation, 1, -1, 47.669, 21.77, 1, "radial"), 1.};
  return mtgs;
}

TEST(Millard2016, AppendixDTorquesOfTheLiftModel) {
  struct Row {
    const char* mtg;
    double q, qdot, a, tau;
  };
  const Row rows[] = {
      {"hip extensor", -1.0, 0, 1, 451.9449},       {"hip extensor", -2.124, 0, 0, 152.5940},
      {"hip extensor", -1.0, 2.0, 0.5, 119.8863},   {"hip extensor", -1.5, -3.0, 0.5, 251.3086},
      {"hip extensor", -1.9, 1.0, 0.2, 150.7740},   {"hip flexor", -0.3, 0, 1, -297.4745},
      {"hip flexor", 0.3, 0, 0, -22.8517},          {"knee extensor", 1.0, 0, 1, -569.8567},
      {"knee extensor", 1.0, -5.0, 0.5, -80.0623},  {"knee extensor", 2.5, 0, 0, -129.2438},
      {"knee flexor", 0.5, 1.0, 0.5, 69.3927},      {"ankle extensor", -0.2, 0, 1, 247.6191},
      {"ankle extensor", -0.6, 0, 0, 73.4386},      {"ankle flexor", 0.1, 0, 1, -88.1874},
      {"lumbar extensor", 0.25, 0, 1, -457.4977},   {"lumbar extensor", 0.45, 1.0, 0.3, -270.2803},
      {"lumbar extensor", 0.45, 0, 0, -75.3638},    {"lumbar flexor", 0.1, 0, 1, 211.6394},
      {"neck extensor", 0.3, 0, 1, -38.5855},       {"shoulder extensor", -1.5, 0, 1, 241.0935},
      {"shoulder flexor", -1.0, 0, 1, -182.0905},   {"elbow extensor", -1.0, 0, 1, 124.4100},
      {"elbow flexor", -1.0, 0, 1, -200.6806},      {"elbow flexor", 0.3, 0, 0, -21.8321},
      {"wrist ulnar deviator", 0.3, 0, 1, 62.7723}, {"wrist radial deviator", -0.3, 0, 1, -45.4896},
  };
  const std::map<std::string, Mtg> mtgs = liftMtgs();
  for (const Row& r : rows) {
    const Mtg& m = mtgs.at(r.mtg);
    EXPECT_NEAR(
        m.muscle.calcJointTorque(m.coordinate_factor * r.q, m.coordinate_factor * r.qdot, r.a),
        r.tau, 1e-3)
        << r.mtg << " q " << r.q << " qdot " << r.qdot << " a " << r.a;
  }
  EXPECT_NEAR(mtgs.at("hip extensor").muscle.getPassiveTorqueScale(), 0.0792226592, 1e-9);
}

TEST(Millard2016, DampingIsProportionalToThePassiveTorque) {
  Millard2016TorqueMuscle hip(DataSet::Gymnast, youngMale(), Gymnast::HipExtension, 0., 1., 1.,
                              "hip");
  const double theta_one = 1.5708;  // t_P = 1 here
  const double omega_max = hip.getMaximumConcentricJointAngularVelocity();
  TorqueMuscleInfo info;
  hip.calcTorqueMuscleInfo(theta_one, -omega_max, 0., info);
  EXPECT_NEAR(info.fiberPassiveTorqueAngleMultiplier, 1.0, 1e-12);
  EXPECT_NEAR(info.fiberDampingTorque, 0.1 * hip.getMaximumActiveIsometricTorque(), 1e-9);
  EXPECT_NEAR(info.fiberPassiveTorque, 1.1 * hip.getMaximumActiveIsometricTorque(), 1e-9);
  // No damping where the passive curve is slack.
  hip.calcTorqueMuscleInfo(0.2, -omega_max, 0.5, info);
  EXPECT_EQ(info.fiberNormDampingTorque, 0.);
}

TEST(Millard2016, ActivationInvertsTheTorque) {
  const std::map<std::string, Mtg> mtgs = liftMtgs();
  for (const auto& entry : mtgs) {
    const Millard2016TorqueMuscle& m = entry.second.muscle;
    for (double a : {0.05, 0.4, 0.9})
      for (double q : {-0.8, 0.2, 0.9}) {
        const double tau = m.calcJointTorque(q, 0.7, a);
        TorqueMuscleSummary summary;
        m.calcActivation(q, 0.7, tau, summary);
        EXPECT_NEAR(summary.activation, a, 1e-10) << entry.first;
        EXPECT_NEAR(m.calcMaximumActiveIsometricTorqueScalingFactor(q, 0.7, a, 2. * tau), 2.,
                    1e-12);
      }
  }
}

TEST(Millard2016, AnalyticDerivativesMatchFiniteDifferences) {
  Millard2016TorqueMuscle m(DataSet::Gymnast, youngMale(), Gymnast::KneeExtension, 0.1, -1., -1.,
                            "knee");
  m.setActiveTorqueAngleCurveBlendingVariable(0.2);
  m.setPassiveTorqueAngleCurveBlendingVariable(0.3);
  m.setTorqueAngularVelocityCurveBlendingVariable(0.1);
  m.setActiveTorqueAngleCurveAngleScaling(1.3);
  m.setPassiveCurveAngleOffset(0.05);
  const double q = -2.3, qdot = 3.0, a = 0.6, h = 1e-6;
  TorqueMuscleInfo info;
  m.calcTorqueMuscleInfo(q, qdot, a, info);
  const auto fd = [&](const std::function<double(double)>& torque_at) {
    return (torque_at(h) - torque_at(-h)) / (2 * h);
  };
  EXPECT_NEAR(info.DjointTorque_DjointAngle,
              fd([&](double d) { return m.calcJointTorque(q + d, qdot, a); }), 1e-5);
  EXPECT_NEAR(info.DjointTorque_DjointAngularVelocity,
              fd([&](double d) { return m.calcJointTorque(q, qdot + d, a); }), 1e-5);
  EXPECT_NEAR(info.DjointTorque_Dactivation,
              fd([&](double d) { return m.calcJointTorque(q, qdot, a + d); }), 1e-5);
  EXPECT_NEAR(info.jointStiffness, info.DjointTorque_DjointAngle, 1e-9);
  auto parameter = [&](const std::function<void(double)>& set, double value) {
    return fd([&](double d) {
      set(value + d);
      const double tau = m.calcJointTorque(q, qdot, a);
      set(value);
      return tau;
    });
  };
  const double tau_iso = m.getMaximumActiveIsometricTorque();
  EXPECT_NEAR(info.DjointTorque_DmaximumIsometricTorque,
              parameter([&](double v) { m.setMaximumActiveIsometricTorque(v); }, tau_iso), 1e-5);
  const double omega_max = std::fabs(m.getMaximumConcentricJointAngularVelocity());
  EXPECT_NEAR(
      info.DjointTorque_DmaximumAngularVelocity,
      parameter([&](double v) { m.setMaximumConcentricJointAngularVelocity(v); }, omega_max), 1e-4);
  EXPECT_NEAR(info.DjointTorque_DactiveTorqueAngleAngleScaling,
              parameter([&](double v) { m.setActiveTorqueAngleCurveAngleScaling(v); }, 1.3), 1e-4);
  EXPECT_NEAR(info.DjointTorque_DpassiveTorqueAngleCurveAngleOffset,
              parameter([&](double v) { m.setPassiveCurveAngleOffset(v); }, 0.05), 1e-4);
  EXPECT_NEAR(info.DjointTorque_DactiveTorqueAngleBlendingVariable,
              parameter([&](double v) { m.setActiveTorqueAngleCurveBlendingVariable(v); }, 0.2),
              1e-4);
  EXPECT_NEAR(info.DjointTorque_DpassiveTorqueAngleBlendingVariable,
              parameter([&](double v) { m.setPassiveTorqueAngleCurveBlendingVariable(v); }, 0.3),
              1e-4);
  EXPECT_NEAR(info.DjointTorque_DtorqueAngularVelocityBlendingVariable,
              parameter([&](double v) { m.setTorqueAngularVelocityCurveBlendingVariable(v); }, 0.1),
              1e-4);
}

TEST(Millard2016, Anderson2007IsScaledBySubjectSize) {
  Millard2016TorqueMuscle hip(DataSet::Anderson2007, youngMale(1.732, 69.),
                              Anderson2007::HipExtension, 0., 1., 1., "anderson hip");
  // tau_iso = c1 m h g, omega_max = |2 c4 c5 / (c5 - 3 c4)| (Anderson 2007, Table 3).
  EXPECT_NEAR(hip.getMaximumActiveIsometricTorque(), 0.161 * 69. * 1.732 * 9.81, 1e-9);
  EXPECT_NEAR(hip.getMaximumConcentricJointAngularVelocity(),
              std::fabs(2. * 1.578 * 3.19 / (3.19 - 3. * 1.578)), 1e-9);
  EXPECT_NEAR(hip.getActiveTorqueAngleCurve().calcValue(0.932), 1.0, 1e-12);
  EXPECT_NEAR(hip.getTorqueAngularVelocityCurve().calcValue(-1.), 1.1 + 0.2 * 0.242, 1e-12);
  Millard2016TorqueMuscle ankle(DataSet::Anderson2007, youngMale(), Anderson2007::AnkleExtension,
                                0., 1., 1., "ank");
  // Lift-model §5.7: the Gymnast ankle rows are Anderson's young male ankle.
  EXPECT_NEAR(ankle.getMaximumConcentricJointAngularVelocity(), 11.764643, 1e-6);
  EXPECT_NEAR(ankle.getTorqueVelocityMultiplierAtHalfOmegaMax(), 0.410591, 1e-3);
  Millard2016TorqueMuscle female(
      DataSet::Anderson2007,
      SubjectInformation{GenderSet::Female, AgeGroupSet::SeniorOver65, 1.6, 60.},
      Anderson2007::KneeFlexion, 0., 1., 1., "knee");
  EXPECT_NEAR(female.getMaximumActiveIsometricTorque(), 0.06 * 60. * 1.6 * 9.81, 1e-9);
}

TEST(Millard2016, BadInputIsNamed) {
  const auto message = sinew_test::errorMessage;
  SubjectInformation female = youngMale();
  female.gender = GenderSet::Female;
  EXPECT_NE(message([&] {
              Millard2016TorqueMuscle(DataSet::Gymnast, female, Gymnast::HipExtension, 0, 1, 1,
                                      "g");
            }).find("one young male"),
            std::string::npos);
  EXPECT_NE(message([&] {
              Millard2016TorqueMuscle(DataSet::Anderson2007, youngMale(),
                                      JointTorqueSet::ElbowFlexion, 0, 1, 1, "a");
            }).find("hip, knee and ankle"),
            std::string::npos);
  EXPECT_NE(message([&] {
              Millard2016TorqueMuscle(DataSet::Gymnast, youngMale(), Gymnast::HipExtension, 0, 2, 1,
                                      "s");
            }).find("+1 or -1"),
            std::string::npos);
  EXPECT_NE(message([&] {
              Millard2016TorqueMuscle(DataSet::Gymnast, youngMale(1.7, 0.), Gymnast::HipExtension,
                                      0, 1, 1, "m");
            }).find("positive"),
            std::string::npos);
  EXPECT_NE(message([&] {
              Millard2016TorqueMuscle(DataSet::Gymnast, youngMale(), 99, 0, 1, 1, "j");
            }).find("JointTorqueSet"),
            std::string::npos);
  Millard2016TorqueMuscle m(DataSet::Gymnast, youngMale(), Gymnast::HipExtension, 0., 1., 1.,
                            "hip");
  EXPECT_NE(message([&] { m.setActiveTorqueAngleCurveBlendingVariable(1.5); }).find("[0, 1]"),
            std::string::npos);
  EXPECT_NE(message([&] { m.setNormalizedDampingCoefficient(-0.1); }).find("'hip'"),
            std::string::npos);
  EXPECT_NE(message([&] { m.calcJointTorque(std::nan(""), 0., 0.5); }).find("non-finite"),
            std::string::npos);
  EXPECT_NE(message([&] { m.setMaximumConcentricJointAngularVelocity(0.); }).find("zero"),
            std::string::npos);
  Millard2016TorqueMuscle empty;
  EXPECT_NE(message([&] { empty.calcJointTorque(0., 0., 0.5); }).find("default-constructed"),
            std::string::npos);
  TorqueMuscleParameterFittingData not_converged;
  EXPECT_NE(message([&] { m.setFittedParameters(not_converged); }).find("did not converge"),
            std::string::npos);
  // Activations outside [0, 1] gave torques beyond the muscle's strength
  // (89 N m at 1.5), a NaN torque a NaN activation (issue 28).
  for (const double a : {1.5, -0.1, 1.02})
    EXPECT_NE(message([&] {
                m.calcJointTorque(0.5, 0., a);
              }).find("'hip': expected an activation in [0, 1], got"),
              std::string::npos)
        << a;
  TorqueMuscleInfo info;
  EXPECT_NE(message([&] { m.calcTorqueMuscleInfo(0.5, 0., 2., info); }).find("[0, 1]"),
            std::string::npos);
  // The bounds an interior-point optimiser relaxes by 1e-8 still evaluate, and
  // so do the activations of a converged SQP solution (the authors' -0.0052).
  EXPECT_NO_THROW(m.calcJointTorque(0.5, 0., 1. + 1e-8));
  EXPECT_NO_THROW(m.calcJointTorque(0.5, 0., -1e-8));
  EXPECT_NO_THROW(m.calcJointTorque(0.5, 0., -0.0052));
  TorqueMuscleSummary summary;
  EXPECT_NE(message([&] {
              m.calcActivation(0.5, 0., std::nan(""), summary);
            }).find("calcActivation: expected a finite joint torque, got nan"),
            std::string::npos);
  EXPECT_NE(message([&] { m.calcActivation(std::nan(""), 0., 10., summary); }).find("non-finite"),
            std::string::npos);
  EXPECT_NE(message([&] {
              m.calcMaximumActiveIsometricTorqueScalingFactor(0.5, 0., 1., std::nan(""));
            }).find("finite joint torque"),
            std::string::npos);
  // calcActivation is not clamped (RBDL): a torque beyond the strength needs a > 1.
  m.calcActivation(0.5, 0., 2. * m.calcJointTorque(0.5, 0., 1.), summary);
  EXPECT_GT(summary.activation, 1.);
}

}  // namespace

#ifdef RBDL_BUILD_ADDON_MUSCLE_FITTING
namespace {

/// Largest activation the muscle needs for the samples, and whether its
/// passive torque exceeds any sample (with the sample's sign).
double requiredActivation(const Millard2016TorqueMuscle& m, const VectorNd& q, const VectorNd& qd,
                          const VectorNd& tau, bool& passive_too_large) {
  double a_max = 0.;
  passive_too_large = false;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    TorqueMuscleSummary s;
    m.calcActivation(q[j], qd[j], tau[j], s);
    a_max = std::max(a_max, s.activation);
    passive_too_large =
        passive_too_large ||
        m.getJointTorqueSign() * (m.calcJointTorque(q[j], qd[j], 0.) - tau[j]) > 1e-6;
  }
  return a_max;
}

TEST(Fitting, MakesAnInfeasibleProfileFeasibleAndKeepsAFeasibleOne) {
  Millard2016TorqueMuscle hip(DataSet::Gymnast, youngMale(), Gymnast::HipExtension, 0., 1., 1.,
                              "hip");
  const int n = 40;
  VectorNd q(n), qd(n), tau(n);
  for (int j = 0; j < n; ++j) {
    q[j] = 0.2 + 1.6 * j / (n - 1);
    qd[j] = 6.0 * std::sin(0.3 * j);
    tau[j] = 1.6 * hip.calcJointTorque(q[j], qd[j], 1.0);  // 60 % stronger than the muscle
  }
  bool passive_violation = false;
  ASSERT_GT(requiredActivation(hip, q, qd, tau, passive_violation), 1.0);
  TorqueMuscleParameterFittingData fit;
  TorqueMuscleFittingToolkit::fitTorqueMuscleParameters(hip, q, qd, tau, 1.0, 3.0, fit);
  ASSERT_TRUE(fit.fittingConverged);
  Millard2016TorqueMuscle fitted = hip;
  fitted.setFittedParameters(fit);
  EXPECT_LE(requiredActivation(fitted, q, qd, tau, passive_violation), 1.0 + 1e-6);
  EXPECT_FALSE(passive_violation);
  EXPECT_GE(fitted.getMaximumActiveIsometricTorque(), hip.getMaximumActiveIsometricTorque());
  EXPECT_TRUE(fit.isTorqueMuscleActive);
  // A profile the muscle already produces at half activation needs no change.
  for (int j = 0; j < n; ++j)
    tau[j] = hip.calcJointTorque(q[j], qd[j], 0.5);
  TorqueMuscleParameterFittingData unchanged;
  TorqueMuscleFittingToolkit::fitTorqueMuscleParameters(hip, q, qd, tau, 1.0, 3.0, unchanged);
  ASSERT_TRUE(unchanged.fittingConverged);
  EXPECT_NEAR(unchanged.maximumActiveIsometricTorque, hip.getMaximumActiveIsometricTorque(), 1e-6);
  EXPECT_NEAR(unchanged.maximumAngularVelocity, hip.getMaximumConcentricJointAngularVelocity(),
              1e-6);
  EXPECT_NEAR(unchanged.activeTorqueAngleAngleScaling, 1.0, 1e-6);
  EXPECT_NEAR(unchanged.passiveTorqueAngleCurveOffset, 0.0, 1e-6);
  // Bad input.
  EXPECT_THROW(TorqueMuscleFittingToolkit::fitTorqueMuscleParameters(hip, q, VectorNd(3), tau, 1.0,
                                                                     3.0, fit),
               Errors::RBDLSizeMismatchError);
  EXPECT_THROW(
      TorqueMuscleFittingToolkit::fitTorqueMuscleParameters(hip, q, qd, tau, 1.5, 3.0, fit),
      Errors::RBDLInvalidParameterError);
}

}  // namespace
#endif

namespace {

// RBDL 3.3.1 returns, for the Anderson 2007 set, the zero of the passive curve
// without the passive-curve angle offset (while it evaluates the curve at
// fibre angle - offset), and for the Gymnast set checks its zero at the
// unshifted argument, getting NaN whenever the offset is not 0 (see
// docs/coming-from-rbdl.md). Sinew's angle is where the passive torque vanishes.
TEST(Millard2016, SmallestPassiveTorqueAngleFollowsTheCurveOffset) {
  struct Case {
    DataSet::item set;
    int joint;
    const char* name;
  };
  for (const Case& c : {Case{DataSet::Anderson2007, Anderson2007::HipFlexion, "hip flexor"},
                        Case{DataSet::Gymnast, Gymnast::LumbarExtension, "lumbar extensor"}}) {
    Millard2016TorqueMuscle m(c.set, youngMale(), c.joint, 0., 1., 1., c.name);
    const double unshifted = m.getJointAngleAtSmallestNormalizedPassiveIsometricTorque();
    m.setPassiveCurveAngleOffset(0.1);
    const double angle = m.getJointAngleAtSmallestNormalizedPassiveIsometricTorque();
    ASSERT_TRUE(std::isfinite(angle)) << c.name;
    EXPECT_NEAR(std::fabs(angle - unshifted), 0.1, 1e-12) << c.name;
    TorqueMuscleInfo info;
    m.calcTorqueMuscleInfo(angle, 0., 0., info);
    EXPECT_LT(std::fabs(info.fiberPassiveTorqueAngleMultiplier), 1e-6) << c.name;
  }
}

}  // namespace

namespace {

// RBDL's programs index TorqueMuscleInfo::fittingInfo (23 second derivatives
// in RBDL's layout); each entry is checked against central differences of the
// analytic first derivatives.
TEST(Millard2016, FittingInfoHoldsRbdlsSecondDerivatives) {
  Millard2016TorqueMuscle m(DataSet::Gymnast, youngMale(), Gymnast::HipExtension, 0.1, 1., 1.,
                            "hip");
  m.setActiveTorqueAngleCurveBlendingVariable(0.2);
  m.setPassiveTorqueAngleCurveBlendingVariable(0.3);
  m.setTorqueAngularVelocityCurveBlendingVariable(0.1);
  m.setActiveTorqueAngleCurveAngleScaling(1.3);
  m.setPassiveCurveAngleOffset(0.05);
  m.setNormalizedDampingCoefficient(0.1);
  const double q = 1.3, qdot = -2.0, a = 0.6, h = 1e-5;
  const double omega_max = std::fabs(m.getMaximumConcentricJointAngularVelocity());
  TorqueMuscleInfo info;
  m.calcTorqueMuscleInfo(q, qdot, a, info);
  ASSERT_EQ(info.fittingInfo.size(), 23);
  const VectorNd H = info.fittingInfo;
  typedef double TorqueMuscleInfo::*Field;
  const auto fd = [&](const std::function<void(double)>& set, double value, Field field) {
    TorqueMuscleInfo hi, lo;
    set(value + h);
    m.calcTorqueMuscleInfo(q, qdot, a, hi);
    set(value - h);
    m.calcTorqueMuscleInfo(q, qdot, a, lo);
    set(value);
    return (hi.*field - lo.*field) / (2. * h);
  };
  const auto lambdaV = [&](double v) { m.setTorqueAngularVelocityCurveBlendingVariable(v); };
  const auto offset = [&](double v) { m.setPassiveCurveAngleOffset(v); };
  const auto scaling = [&](double v) { m.setActiveTorqueAngleCurveAngleScaling(v); };
  const auto omegaMax = [&](double v) { m.setMaximumConcentricJointAngularVelocity(v); };
  struct Entry {
    int index;
    std::function<void(double)> set;
    double value;
    Field field;
  };
  const std::vector<Entry> entries{
      {1, lambdaV, 0.1, &TorqueMuscleInfo::DjointTorque_DactiveTorqueAngleBlendingVariable},
      {8, offset, 0.05, &TorqueMuscleInfo::DjointTorque_DpassiveTorqueAngleBlendingVariable},
      {9, offset, 0.05, &TorqueMuscleInfo::DjointTorque_DpassiveTorqueAngleCurveAngleOffset},
      {11, offset, 0.05, &TorqueMuscleInfo::DfiberPassiveTorqueAngleMultiplier_DblendingVariable},
      {12, offset, 0.05, &TorqueMuscleInfo::DfiberPassiveTorqueAngleMultiplier_DangleOffset},
      {13, scaling, 1.3, &TorqueMuscleInfo::DjointTorque_DactiveTorqueAngleAngleScaling},
      {14, omegaMax, omega_max, &TorqueMuscleInfo::DjointTorque_DactiveTorqueAngleAngleScaling},
      {15, omegaMax, omega_max, &TorqueMuscleInfo::DjointTorque_DmaximumAngularVelocity},
      {17, omegaMax, omega_max,
       &TorqueMuscleInfo::DjointTorque_DpassiveTorqueAngleBlendingVariable},
      {20, omegaMax, omega_max,
       &TorqueMuscleInfo::DjointTorque_DpassiveTorqueAngleCurveAngleOffset},
      {21, offset, 0.05, &TorqueMuscleInfo::DjointTorque_DpassiveTorqueAngleBlendingVariable},
      {22, offset, 0.05, &TorqueMuscleInfo::DjointTorque_DpassiveTorqueAngleCurveAngleOffset}};
  for (const Entry& e : entries) {
    const double expected = fd(e.set, e.value, e.field);
    EXPECT_NEAR(H[e.index], expected, 1e-4 * (1. + std::fabs(expected))) << "entry " << e.index;
  }
  // The blending variables enter linearly: their squares vanish.
  for (int k : {0, 2, 5, 10, 18})
    EXPECT_EQ(H[k], 0.) << "entry " << k;
  // A non-trivial state: the checked entries are not all zero.
  EXPECT_GT(std::fabs(H[9]) + std::fabs(H[13]) + std::fabs(H[15]), 1e-3);
}

}  // namespace
