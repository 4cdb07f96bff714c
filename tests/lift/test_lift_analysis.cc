// The RKF45 integrator, the recorded-trial reader, the inverse dynamics of
// the recorded lift and the forward simulation of the lift model.
#include "error_message.h"
#include "lift/analysis.h"
#include "lift/lift_ocp.h"
#include "lift/simulation.h"
#include "lift/stoop2.h"

#include <gtest/gtest.h>
#include <ocp/rkf45.h>
#include <rbdl/rbdl_errors.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>

using namespace sinew::lift;
using namespace RigidBodyDynamics;
using RigidBodyDynamics::Math::VectorNd;
using sinew_test::errorMessage;

namespace {

const std::string kTrial = std::string(SINEW_DATA_DIR) + "/stoop2";

bool haveTrial() {
  struct stat info;
  return stat((kTrial + "/q_stoop2.csv").c_str(), &info) == 0;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// dx/dt = A x with the exact solution known: the error meets the tolerance.
TEST(Rkf45, HarmonicOscillatorToTolerance) {
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    VectorNd x(2);
    x << 1., 0.;
    sinew::ocp::Rkf45Options options;
    options.absolute_tolerance = options.relative_tolerance = tol;
    const auto stats = sinew::ocp::integrateRkf45(
        [](double, const VectorNd& s, VectorNd& d) {
          d.resize(2);
          d << s[1], -4. * s[0];
        },
        0., 3., x, options);
    EXPECT_NEAR(x[0], std::cos(6.), 200. * tol) << tol;
    EXPECT_NEAR(x[1], -2. * std::sin(6.), 400. * tol) << tol;
    EXPECT_GT(stats.accepted_steps, 3);
  }
}

TEST(Rkf45, ObserverSeesEveryAcceptedStepAndTheEnd) {
  VectorNd x = VectorNd::Ones(1);
  int calls = 0;
  double last_t = -1.;
  const auto stats = sinew::ocp::integrateRkf45(
      [](double, const VectorNd& s, VectorNd& d) { d = -s; }, 0., 2., x, sinew::ocp::Rkf45Options(),
      [&](double t, const VectorNd&) { ++calls, last_t = t; });
  EXPECT_EQ(calls, stats.accepted_steps + 1);
  EXPECT_EQ(last_t, 2.);
  EXPECT_NEAR(x[0], std::exp(-2.), 1e-7);
}

TEST(Rkf45, FailuresNameTheTime) {
  // x' = x^2 from x(0) = 1 blows up at t = 1: the step size underflows there.
  VectorNd x = VectorNd::Ones(1);
  try {
    sinew::ocp::integrateRkf45([](double, const VectorNd& s, VectorNd& d) { d = s.cwiseAbs2(); },
                               0., 2., x);
    FAIL() << "no exception";
  } catch (const sinew::ocp::IntegrationError& e) {
    EXPECT_NEAR(e.time, 1., 1e-3);
    EXPECT_TRUE(contains(e.what(), "at t = ")) << e.what();
  }
  VectorNd y = VectorNd::Ones(1);
  EXPECT_TRUE(contains(errorMessage([&] {
                         sinew::ocp::integrateRkf45(
                             [](double t, const VectorNd&, VectorNd& d) {
                               d = VectorNd::Constant(1, t > 0.5 ? NAN : 1.);
                             },
                             0., 1., y);
                       }),
                       "not finite at t = "));
  EXPECT_THROW(
      sinew::ocp::integrateRkf45([](double, const VectorNd& s, VectorNd& d) { d = s; }, 1., 0., y),
      Errors::RBDLInvalidParameterError);
}

TEST(Stoop2, CsvErrorsNameFileLineAndColumn) {
  EXPECT_TRUE(contains(errorMessage([] { readNumericCsv("/nonexistent/q.csv"); }),
                       "cannot open '/nonexistent/q.csv'"));
  const std::string bad_number = writeTemp("bad_number.csv", "1, 2, 3\n4, x5, 6\n");
  EXPECT_TRUE(contains(errorMessage([&] { readNumericCsv(bad_number, 3); }),
                       bad_number + ":2:2: not a number: 'x5'"));
  const std::string short_row = writeTemp("short_row.csv", "1,2,3\n4,5\n");
  EXPECT_TRUE(contains(errorMessage([&] { readNumericCsv(short_row); }),
                       short_row + ":2: expected 3 columns, got 2"));
  const std::string not_finite = writeTemp("nan.csv", "1,nan\n");
  EXPECT_TRUE(contains(errorMessage([&] { readNumericCsv(not_finite, 2); }),
                       not_finite + ":1:2: non-finite value 'nan'"));
  const std::string empty_field = writeTemp("empty.csv", "1,,2\n");
  EXPECT_TRUE(contains(errorMessage([&] { readNumericCsv(empty_field, 3); }), ":1:2: empty field"));
  const std::string empty = writeTemp("nothing.csv", "");
  EXPECT_TRUE(contains(errorMessage([&] { readNumericCsv(empty); }), "no data rows"));
  // The trial's subnormal values are read (strtod reports them as ERANGE).
  const std::string subnormal = writeTemp("subnormal.csv", "-1.3906143392849755e-309, 2\n");
  EXPECT_NEAR(readNumericCsv(subnormal, 2)(0, 0), 0., 1e-300);
  // Controls files: header, then strictly increasing times.
  const std::string backwards = writeTemp("controls.csv", "t,a\n0,0.1\n0.5,0.2\n0.5,0.3\n");
  EXPECT_TRUE(contains(errorMessage([&] { ControlSchedule::fromCsv(backwards, 1); }),
                       backwards + ":4:1: times must increase strictly"));
}

TEST(Stoop2, TrialLoadsAndMapsOntoTheLumpedModel) {
  ASSERT_TRUE(haveTrial()) << kTrial << " not found";
  const Stoop2Trial trial = loadStoop2(kTrial);
  ASSERT_EQ(trial.rows(), 196);
  EXPECT_EQ(trial.lastLoadedRow(), 109);
  const VectorNd q0 = trial.lumpedQ(0);
  const LiftModel human(Case::HumanOnly);
  const VectorNd start = human.startPose();
  EXPECT_LT((q0 - start).cwiseAbs().maxCoeff(), 1e-12);  // §2.6 start pose = row 0
  EXPECT_NEAR(trial.lumpedQ(195)[human.coordinates().knee], 0.062030, 1e-5);
  // A missing file of the trial is named.
  EXPECT_TRUE(contains(errorMessage([] { loadStoop2("/nonexistent"); }),
                       "cannot open '/nonexistent/time_stoop2.csv'"));
}

// The gaze rows' line of sight is the recorded subject's: the box's direction
// from the eyes, over the whole recorded lift, averages kGazeLineOfSight and
// stays inside the rows' band with more than 8 degrees to spare at each end.
TEST(Stoop2, TheRecordedSubjectKeepsTheBoxInViewAsTheGazeRowsRequire) {
  ASSERT_TRUE(haveTrial()) << kTrial << " not found";
  const Stoop2Trial trial = loadStoop2(kTrial);
  LiftModel human(Case::HumanOnly);
  double sum = 0., lowest = 1e9, highest = -1e9;
  for (int row = 0; row < trial.rows(); ++row) {
    const double angle = boxGazeAngle(human, trial.lumpedQ(row));
    sum += angle, lowest = std::min(lowest, angle), highest = std::max(highest, angle);
  }
  const double deg = M_PI / 180.;
  EXPECT_NEAR(sum / trial.rows(), kGazeLineOfSight, 0.5 * deg);
  EXPECT_GT(lowest, kGazeLineOfSight - kGazeHalfAngle + 8. * deg);
  EXPECT_LT(highest, kGazeLineOfSight + kGazeHalfAngle - 8. * deg);
}

// stoop2 README §7, "Lumped model" column, and the authors' figures from the files.
TEST(Stoop2, InverseDynamicsOfTheRecordedLift) {
  ASSERT_TRUE(haveTrial()) << kTrial << " not found";
  const LiftModel human(Case::HumanOnly);
  const LiftMuscles muscles(human);
  const RecordedLiftAnalysis r = analyseRecordedLift(human, muscles, loadStoop2(kTrial));
  EXPECT_NEAR(r.fx.mean, 5.5, 0.05);
  EXPECT_NEAR(r.fx.sd, 4.5, 0.05);
  EXPECT_NEAR(r.fx.peak, 21.3, 0.05);
  EXPECT_NEAR(r.fz.mean, 7.7, 0.05);
  EXPECT_NEAR(r.fz.sd, 3.6, 0.05);
  EXPECT_NEAR(r.fz.peak, 17.3, 0.05);
  EXPECT_NEAR(r.my.mean, 3.9, 0.05);
  EXPECT_NEAR(r.my.sd, 2.6, 0.05);
  EXPECT_NEAR(r.my.peak, 11.2, 0.05);
  EXPECT_NEAR(r.authors_fx.mean, 4.98, 0.005);
  EXPECT_NEAR(r.authors_fx.sd, 3.97, 0.005);
  EXPECT_NEAR(r.authors_fz.peak, 19.3, 0.05);
  EXPECT_NEAR(r.authors_my.peak, 11.6, 0.05);
  EXPECT_NEAR(r.peak_lumbar_flexion_deg, 13.65, 0.005);
  EXPECT_NEAR(r.peak_lumbar_flexion_time, 0.90, 1e-9);
  EXPECT_NEAR(r.peak_l5s1_extension_moment, -197.0, 0.05);
  EXPECT_NEAR(r.peak_l5s1_time, 2.32, 1e-9);
  EXPECT_NEAR(r.peak_knee_flexion_deg, 48.6, 0.05);
  EXPECT_NEAR(r.peak_knee_torque, 53.6, 0.05);
  EXPECT_NEAR(r.peak_hip_flexion_deg, 120.7, 0.05);
  EXPECT_NEAR(r.peak_hip_torque, 256.1, 0.05);
  // §5.5 says the strengthened hip extensors need below 75 % for the subject's
  // torques; with eq. 6 (joint damping included) the lumped model needs more,
  // without the damping term less (README, "Analysis of the recorded lift").
  EXPECT_GT(r.peak_hip_extensor_activation, 0.75);
  EXPECT_LT(r.peak_hip_extensor_activation, 1.0);
  EXPECT_LT(r.peak_hip_extensor_activation_without_damping, r.peak_hip_extensor_activation);
  // The activations reproduce our inverse-dynamics joint torques.
  for (size_t i = 0; i < r.time.size(); i += 13) {
    const VectorNd tau = muscles.netJointTorques(r.q[i], r.qdot[i], r.activations[i]);
    for (int j : human.coordinates().actuatedHumanJoints())
      EXPECT_NEAR(tau[j], r.tau[i][j], 1e-8) << "t = " << r.time[i] << " joint " << j;
  }
}

// The human standing with the static activations stays upright for 1 s.
TEST(LiftSimulation, StandingWithStaticActivationsStaysUpright) {
  const LiftModel human(Case::HumanOnly);
  const LiftMuscles muscles(human);
  const VectorNd q0 = human.startPose();
  const StaticEquilibrium still = staticEquilibrium(human, muscles, Phase::Bend, q0);
  SimulationOptions options;
  options.duration = 1.0;
  options.sample_interval = 0.1;
  const SimulationResult r = simulate(human, muscles, ControlSchedule::constant(still.activations),
                                      q0, VectorNd::Zero(15), options);
  const SimulationSample& end = r.samples.back();
  EXPECT_EQ(end.t, 1.0);
  EXPECT_LT((end.q - q0).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(r.max_position_drift, 1e-9);
  EXPECT_LT(r.max_velocity_drift, 1e-9);
  EXPECT_LT(r.max_energy_error, 1e-6);
}

// Relaxed muscles: the body sags, the feet and box stay put, energy balances.
TEST(LiftSimulation, FallingWithLowActivationKeepsConstraintsAndEnergyBalance) {
  const LiftModel human(Case::HumanOnly);
  const LiftMuscles muscles(human);
  const VectorNd q0 = human.startPose();
  SimulationOptions options;
  options.duration = 0.3;
  options.sample_interval = 0.05;
  const SimulationResult r = simulate(human, muscles, ControlSchedule::constant(VectorNd::Zero(18)),
                                      q0, VectorNd::Zero(15), options);
  EXPECT_GT((r.samples.back().q - q0).cwiseAbs().maxCoeff(), 1e-3);  // it moves
  EXPECT_LT(r.max_position_drift, 1e-6);
  EXPECT_LT(r.max_velocity_drift, 1e-6);
  EXPECT_LT(r.max_energy_error, 1e-4);
  EXPECT_TRUE(contains(errorMessage([&] {
                         simulate(human, muscles, ControlSchedule::constant(VectorNd::Zero(20)), q0,
                                  VectorNd::Zero(15), options);
                       }),
                       "expected the controls of size 18, got 20"));
}

}  // namespace
