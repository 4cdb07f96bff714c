// Validation of the lift formulation against the authors' converged solutions
// (data/authors-solutions): the muscle torque generators, the dynamics and
// the cost, evaluated at the authors' optimum, give the authors' values; the
// authors' variant of the formulation holds there row by row.
#include "error_message.h"
#include "lift/authors_solution.h"
#include "lift/lift_ocp.h"
#include "lift/simulation.h"
#include "lift/validity.h"

#include <rbdl/rbdl_errors.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

using namespace sinew::lift;
using namespace sinew;
using sinew_test::errorMessage;

namespace {

const std::string kSolutions = std::string(SINEW_DATA_DIR) + "/authors-solutions";

std::string folder(Case which) {
  return kSolutions + (which == Case::HumanOnly ? "/human" : "/exo");
}

std::string writeTemporary(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(AuthorsSolution, ReadsBothResultsFiles) {
  for (Case which : {Case::HumanOnly, Case::WithExo}) {
    const AuthorsSolution s = loadAuthorsSolution(folder(which), which);
    const LiftModel lift(which);
    ASSERT_EQ(s.trajectory.states.size(), 43u);
    ASSERT_EQ(s.trajectory.controls.size(), 43u);
    ASSERT_EQ(s.node_times.size(), 43u);
    EXPECT_EQ(s.trajectory.states[0].size(), 2 * static_cast<int>(lift.dofCount()));
    EXPECT_EQ(s.trajectory.controls[0].size(), lift.hasExo() ? 20 : 18);
    EXPECT_DOUBLE_EQ(s.durations[1], 0.72);
    EXPECT_NEAR(s.node_times[42], s.durations[0] + s.durations[1] + s.durations[2], 1e-12);
    // The start pose is the recorded one (exo: the module origin of the weld).
    const VectorNd start = lift.startPose();
    EXPECT_LT((s.trajectory.states[0].head(lift.dofCount()) - start).cwiseAbs().maxCoeff(), 2e-5);
    // Piecewise-linear controls, continuous inside and across phases.
    double jump = 0.;
    for (size_t k = 0; k + 1 < s.trajectory.controls.size(); ++k) {
      const int phase = k < 15 ? 0 : k < 27 ? 1 : 2;
      const double h = s.durations[static_cast<size_t>(phase)] / (phase == 1 ? 12 : 15);
      jump = std::max(
          jump, (s.trajectory.controls[k] + h * s.control_slopes[k] - s.trajectory.controls[k + 1])
                    .cwiseAbs()
                    .maxCoeff());
    }
    EXPECT_LT(jump, 1e-9);
  }
  EXPECT_NEAR(loadAuthorsSolution(folder(Case::HumanOnly), Case::HumanOnly).objective, 0.211444,
              1e-6);
  EXPECT_NEAR(loadAuthorsSolution(folder(Case::WithExo), Case::WithExo).objective, 0.117490, 1e-6);
}

TEST(AuthorsSolution, MalformedResultsFilesNameFileAndLine) {
  const std::string bad = writeTemporary("bad_results.txt", "obj\n  0: 1.0\n  2: 3.0\n");
  EXPECT_NE(
      errorMessage([&] { readMuscodResults(bad); }).find("bad_results.txt:3: expected index 1"),
      std::string::npos);
  const std::string orphan = writeTemporary("orphan_results.txt", "  0: 1.0\n");
  EXPECT_NE(errorMessage([&] { readMuscodResults(orphan); }).find("a value before any block name"),
            std::string::npos);
  const std::string text = writeTemporary("text_results.txt", "obj\n  0: one\n");
  EXPECT_NE(
      errorMessage([&] { readMuscodResults(text); }).find("text_results.txt:2: malformed value"),
      std::string::npos);
  EXPECT_THROW(readMuscodResults(kSolutions + "/nowhere.txt"),
               RigidBodyDynamics::Errors::RBDLInvalidFileError);
  // A results file without the blocks of a solution.
  std::ofstream(::testing::TempDir() + "/wholebodylifter2d.txt") << "obj\n  1.0\n";
  EXPECT_NE(errorMessage([&] {
              loadAuthorsSolution(::testing::TempDir(), Case::HumanOnly);
            }).find("missing block 'kktt'"),
            std::string::npos);
}

// The 18 MTGs (no passive wrist torque) and the joint damping reproduce the
// nine joint torques the authors stored with their human-only solution.
TEST(AuthorsSolution, MuscleTorqueGeneratorsReproduceTheStoredJointTorques) {
  const MatrixNd samples = loadAuthorsAugmentedTrajectory(folder(Case::HumanOnly));
  ASSERT_GT(samples.rows(), 4000);
  const LiftModel lift(Case::HumanOnly);
  const LiftMuscles muscles(lift);
  using Columns = AugmentedColumns;
  const std::array<int, 9> joints = lift.coordinates().actuatedHumanJoints();
  std::array<double, 9> worst{};
  for (Eigen::Index r = 0; r < samples.rows(); ++r) {
    const VectorNd q = samples.row(r).segment(Columns::states, 15).transpose();
    const VectorNd qdot = samples.row(r).segment(Columns::states + 15, 15).transpose();
    const VectorNd a = samples.row(r).segment(Columns::controls, 18).transpose();
    const VectorNd tau = controlTorques(lift, muscles, q, qdot, a).tau;
    for (size_t j = 0; j < joints.size(); ++j)
      worst[j] =
          std::max(worst[j], std::fabs(tau[joints[j]] - samples(r, Columns::tau + joints[j])));
  }
  for (size_t j = 0; j < joints.size(); ++j)
    EXPECT_LT(worst[j], 2e-3) << "joint " << j << " (hip ... wrist): largest difference "
                              << worst[j] << " N m";
}

/// The NLP of a case at the authors' grid, with the authors' dynamics.
struct AuthorsNlp {
  explicit AuthorsNlp(Case which) : AuthorsNlp(which, authorsFormulation(which)) {}
  AuthorsNlp(Case which, LiftFormulation formulation)
      : solution(loadAuthorsSolution(folder(which), which)),
        system(which, LiftOcpSettings().intervals, formulation),
        problem(system, liftPhases(LiftOcpSettings())) {}
  AuthorsSolution solution;
  LiftShootingSystem system;
  ocp::MultipleShootingProblem problem;
};

/// The largest difference, over the intervals, between the state reached by
/// integrating the authors' piecewise-linear controls from their node state
/// with the study's RKF45 (tolerance 1e-8) and their next node state.
double largestNodeGap(AuthorsNlp& nlp, int& worst_interval) {
  const ocp::ShootingTrajectory& t = nlp.solution.trajectory;
  double worst = 0.;
  for (int k = 0; k < nlp.problem.intervalCount(); ++k) {
    const VectorNd end = nlp.problem.integrateInterval(t, k, 1).back().second;
    const double gap = (end - t.states[static_cast<size_t>(k) + 1]).cwiseAbs().maxCoeff();
    if (gap > worst) worst = gap, worst_interval = k;
  }
  return worst;
}

void expectNodesReproduced(Case which) {
  AuthorsNlp nlp(which);
  int interval = -1;
  const double gap = largestNodeGap(nlp, interval);
  EXPECT_LT(gap, 1e-3) << "largest gap " << gap << " after interval " << interval;
}

TEST(AuthorsSolution, IntegratingTheControlsReproducesTheHumanOnlyNodes) {
  expectNodesReproduced(Case::HumanOnly);
}

TEST(AuthorsSolution, IntegratingTheControlsReproducesTheExoNodes) {
  expectNodesReproduced(Case::WithExo);
}

// The evidence for the wrist: each solution is reproduced only with its own
// passive wrist torque; with the other one the wrist rate drifts by radians
// per second within a phase.
TEST(AuthorsSolution, EachSolutionNeedsItsOwnWristPassiveTorque) {
  for (Case which : {Case::HumanOnly, Case::WithExo}) {
    LiftFormulation swapped = authorsFormulation(which);
    swapped.wrist_passive_scale = 1. - swapped.wrist_passive_scale;
    AuthorsNlp nlp(which, swapped);
    int interval = -1;
    EXPECT_GT(largestNodeGap(nlp, interval), 1.) << caseName(which);
  }
}

// The study's cost, 1/4 integral of the squared activations as a quadrature
// state of the shooting intervals, at the authors' controls and durations.
TEST(AuthorsSolution, CostOfTheirControlsIsTheirObjective) {
  for (Case which : {Case::HumanOnly, Case::WithExo}) {
    AuthorsNlp nlp(which);
    double cost = 0.;
    VectorNd g;
    nlp.problem.evaluateValues(nlp.problem.encode(nlp.solution.trajectory), cost, g);
    EXPECT_NEAR(cost / nlp.solution.objective, 1., 1e-3)
        << caseName(which) << ": cost " << cost << ", authors' objective "
        << nlp.solution.objective;
  }
}

// Every node row of the authors' variant (boundary, path and force rows) holds
// at the authors' solution, in the NLP's scaled units.
void expectAuthorsRowsHold(Case which, double tolerance) {
  AuthorsNlp nlp(which);
  const ocp::ShootingTrajectory& t = nlp.solution.trajectory;
  double worst = 0.;
  std::string where = "none";
  for (int k = 0; k < nlp.problem.nodeCount(); ++k) {
    const ocp::NodeInfo info = nlp.problem.nodeInfo(k, t.durations);
    VectorNd c, lower, upper;
    nlp.system.nodeConstraints(info, t.states[static_cast<size_t>(k)],
                               t.controls[static_cast<size_t>(k)], c);
    nlp.system.nodeConstraintBounds(info, lower, upper);
    const VectorNd scale = nlp.system.nodeConstraintScale(info);
    for (Eigen::Index r = 0; r < c.size(); ++r) {
      const double violation = std::max({lower[r] - c[r], c[r] - upper[r], 0.}) / scale[r];
      if (violation > worst)
        worst = violation, where = "node " + std::to_string(k) + " row " + std::to_string(r);
    }
  }
  EXPECT_LT(worst, tolerance) << caseName(which) << ": largest scaled violation " << worst << " at "
                              << where;
}

// The human-only solution agrees with this model less closely than the exo one
// in every measure (node gaps up to 4.4e-4 against 2e-6): its phase-2 force
// ramp row is off by 0.011 N (1.1e-4 scaled, 1e-4 of the hand force), the
// size of that model difference; it is the largest violation of either case.
TEST(AuthorsSolution, AuthorsVariantRowsHoldAtTheHumanOnlySolution) {
  expectAuthorsRowsHold(Case::HumanOnly, 1.5e-4);
}

TEST(AuthorsSolution, AuthorsVariantRowsHoldAtTheExoSolution) {
  expectAuthorsRowsHold(Case::WithExo, 1e-4);
}

/// The validity checks of a solution of `nlp`'s problem, sampled 10 times per interval.
ValidityReport validityOf(AuthorsNlp& nlp, const ocp::ShootingTrajectory& t) {
  std::vector<SolutionSample> samples;
  const int n = nlp.system.stateSize() / 2;
  for (const ocp::MultipleShootingProblem::Sample& s : nlp.problem.denseSamples(t, 10))
    samples.push_back({s.time, s.phase, s.x.head(n), s.x.tail(n), s.u});
  NodeBounds b;
  b.states = t.states, b.controls = t.controls, b.durations = t.durations;
  const ocp::NodeInfo info = nlp.problem.nodeInfo(1, t.durations);
  nlp.system.stateBounds(info, b.state_lower, b.state_upper);
  nlp.system.controlBounds(info, b.control_lower, b.control_upper);
  for (Eigen::Index i = 0; i < b.state_lower.size(); ++i)
    b.state_names.push_back("x" + std::to_string(i));
  for (Eigen::Index i = 0; i < b.control_lower.size(); ++i)
    b.control_names.push_back(i < 18 ? "u_a" + std::to_string(i) : "u_motor" + std::to_string(i));
  for (const ocp::PhaseSpec& p : nlp.problem.phases())
    b.duration_lower.push_back(p.min_duration), b.duration_upper.push_back(p.max_duration);
  return checkValidity(nlp.system.model(), nlp.system.muscles(), samples, b);
}

std::string failuresOf(const ValidityReport& r) {
  std::string all;
  for (const std::string& f : r.failures)
    all += f + "; ";
  return all;
}

// The authors' exo optimum passes every check. Their human-only one fails two:
// its wrist reaches 46 degrees of ulnar deviation, beyond the clinical 30 (+10)
// degrees (their wrist bound is 60 degrees; the default formulation bounds it
// at 40), and during the lift the tilted box passes through the shank (their
// clearance rows hold only for the box's bottom and top centres).
TEST(AuthorsSolution, PassesTheValidityChecksButTheHumanOnlyWristAndShank) {
  for (Case which : {Case::HumanOnly, Case::WithExo}) {
    AuthorsNlp nlp(which);
    const ValidityReport r = validityOf(nlp, nlp.solution.trajectory);
    if (which == Case::HumanOnly) {
      ASSERT_EQ(r.failures.size(), 2u) << failuresOf(r);
      EXPECT_EQ(r.failures[0].rfind("the box overlaps the legs (the ankle-knee segment", 0), 0u);
      EXPECT_EQ(r.failures[1].rfind("wrist ulnar deviation reaches 46.2 deg", 0), 0u);
    } else {
      EXPECT_TRUE(r.valid()) << caseName(which) << ": " << failuresOf(r);
    }
    EXPECT_GT(r.lowest_box_point_m, -1e-3) << caseName(which);
    EXPECT_GT(r.lowest_body_point_m, 0.) << caseName(which);
    ASSERT_EQ(r.joints.size(), physiologicalRanges().size());
  }
}

// The box-leg rows of the default formulation at the authors' node states:
// their exo solution keeps both rear corners of the box in front of the legs
// by more than kBoxLegClearance at every node of phases 2 and 3; in their
// human-only solution the tilted box's rear bottom corner passes behind the
// shank (the validity check's ankle-knee overlap), which these rows exclude.
TEST(AuthorsSolution, BoxLegRowsHoldForTheExoSolutionAndCatchTheHumanOnlyShank) {
  for (Case which : {Case::HumanOnly, Case::WithExo}) {
    AuthorsNlp nlp(which);
    LiftModel lift(which);
    const ocp::ShootingTrajectory& t = nlp.solution.trajectory;
    const int n = static_cast<int>(lift.dofCount());
    double lowest = 1e9;
    for (int k = 0; k < nlp.problem.nodeCount(); ++k) {
      if (nlp.problem.nodeInfo(k, t.durations).phase < 1) continue;
      const std::array<double, 2> clearance =
          boxLegClearances(lift, t.states[static_cast<size_t>(k)].head(n));
      lowest = std::min({lowest, clearance[0], clearance[1]});
    }
    if (which == Case::WithExo)
      EXPECT_GT(lowest, kBoxLegClearance);
    else
      EXPECT_LT(lowest, 0.);
  }
}

// Nothing in the authors' formulation ties the head to the task: their
// optimum tucks the head until the box is 72 degrees (human-only) and 71
// (exo) above the head's x axis, about 118 degrees from the line of sight the
// recorded subject keeps it near, far outside the default formulation's band.
TEST(AuthorsSolution, TheirHeadLeavesTheBoxOutOfView) {
  for (Case which : {Case::HumanOnly, Case::WithExo}) {
    AuthorsNlp nlp(which);
    LiftModel lift(which);
    const int n = static_cast<int>(lift.dofCount());
    double lowest = 1e9;
    for (const VectorNd& x : nlp.solution.trajectory.states)
      lowest = std::min(lowest, boxGazeAngle(lift, x.head(n)));
    EXPECT_LT(lowest, kGazeLineOfSight - kGazeHalfAngle - 80. * M_PI / 180.) << caseName(which);
  }
}

// Each check fails where it should: the box lowered 0.3 m in phase 3 (with the
// hand, so that only the floor check changes), a hip flexed past 130 degrees,
// a muscle activation held on its upper bound at every node.
TEST(AuthorsSolution, ValidityChecksNameWhatFails) {
  AuthorsNlp nlp(Case::HumanOnly);
  const Coordinates& c = nlp.system.model().coordinates();
  ocp::ShootingTrajectory lowered = nlp.solution.trajectory;
  for (size_t k = 27; k < lowered.states.size(); ++k)
    lowered.states[k][c.box_z] -= 0.3;
  std::vector<SolutionSample> samples;
  for (size_t k = 0; k < lowered.states.size(); ++k) {
    const VectorNd& x = lowered.states[k];
    samples.push_back({static_cast<double>(k),
                       k < 15   ? 0
                       : k < 27 ? 1
                                : 2,
                       x.head(15), x.tail(15), lowered.controls[k]});
  }
  NodeBounds none;
  const LiftMuscles& muscles = nlp.system.muscles();
  ValidityReport r = checkValidity(nlp.system.model(), muscles, samples, none);
  ASSERT_FALSE(r.valid());
  EXPECT_NE(failuresOf(r).find("the box goes"), std::string::npos) << failuresOf(r);
  EXPECT_LT(r.lowest_box_point_m, -0.1);

  for (SolutionSample& s : samples)
    s.q[c.hip] = std::min(s.q[c.hip], -140. * M_PI / 180.);
  r = checkValidity(nlp.system.model(), muscles, samples, none);
  EXPECT_NE(failuresOf(r).find("hip flexion reaches 140 deg"), std::string::npos) << failuresOf(r);

  NodeBounds pinned;
  pinned.controls.assign(43, VectorNd::Ones(18));
  pinned.control_lower = VectorNd::Zero(18), pinned.control_upper = VectorNd::Ones(18);
  for (int m = 0; m < 18; ++m)
    pinned.control_names.push_back("u_" + std::to_string(m));
  r = checkValidity(nlp.system.model(), muscles, samples, pinned);
  EXPECT_NE(failuresOf(r).find("u_0 sits on its upper bound at 43 of 43 nodes"), std::string::npos)
      << failuresOf(r);
  EXPECT_THROW(checkValidity(nlp.system.model(), muscles, {}, none),
               RigidBodyDynamics::Errors::RBDLInvalidParameterError);
}

}  // namespace
