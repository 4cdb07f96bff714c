// The compact (reduced-coordinate) lift formulation against the full
// constrained model of the spec: the reconstructed states satisfy every
// eliminated constraint, the reduced motion and the constraint forces are the
// full model's, and its Jacobian matches central differences.
#include "error_message.h"
#include "jacobian_check.h"
#include "lift/compact_ocp.h"

#include <gtest/gtest.h>
#include <ocp/rkf45.h>
#include <rbdl/rbdl.h>

#include <cmath>

using namespace sinew;
using namespace sinew::lift;
using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

namespace {

/// A reduced state near the start pose with non-zero rates, varied per seed.
VectorNd reducedTestState(const CompactLiftSystem& system, int seed) {
  const VectorNd start = system.fullSystem().model().startPose();
  const int ni = static_cast<int>(system.independentCoordinates().size());
  VectorNd x(2 * ni);
  for (int k = 0; k < ni; ++k) {
    x[k] = start[system.independentCoordinates()[static_cast<size_t>(k)]] +
           0.2 * std::sin(1.3 * k + seed);
    x[ni + k] = 0.5 * std::cos(0.7 * k + 2. * seed);
  }
  return x;
}

class CompactLiftCases : public ::testing::TestWithParam<Case> {};

TEST_P(CompactLiftCases, ReconstructedStatesSatisfyTheEliminatedConstraints) {
  CompactLiftSystem compact(GetParam(), {2, 2, 2});
  LiftModel lift(GetParam());
  Model& model = lift.mutableModel();
  const Coordinates& c = lift.coordinates();
  const int n = static_cast<int>(lift.dofCount());
  const VectorNd start = lift.startPose();
  UpdateKinematicsCustom(model, &start, nullptr, nullptr);
  const Vector3d heel0 = CalcBodyToBaseCoordinates(model, start, lift.foot, points::heel, false);
  const Vector3d toe0 = CalcBodyToBaseCoordinates(model, start, lift.foot, points::toe, false);
  const Matrix3d foot0 = CalcBodyWorldOrientation(model, start, lift.foot, false);
  for (int seed = 0; seed < 4; ++seed) {
    for (int phase = 0; phase < 3; ++phase) {
      const VectorNd xr = reducedTestState(compact, seed);
      const VectorNd x = compact.fullState(phase, xr);
      ASSERT_EQ(x.size(), 2 * n);
      // A function of the reduced state: the same after reconstructing another one.
      compact.fullState(phase, reducedTestState(compact, seed + 7));
      EXPECT_LT((compact.fullState(phase, xr) - x).cwiseAbs().maxCoeff(), 1e-14);
      const VectorNd q = x.head(n), qdot = x.tail(n);
      EXPECT_LT((compact.reducedState(x) - xr).norm(), 1e-15);
      UpdateKinematicsCustom(model, &q, nullptr, nullptr);
      // The foot keeps its start pose (heel x, z; toe z; and its pitch).
      EXPECT_LT(
          (CalcBodyToBaseCoordinates(model, q, lift.foot, points::heel, false) - heel0).norm(),
          1e-12);
      EXPECT_NEAR(CalcBodyToBaseCoordinates(model, q, lift.foot, points::toe, false).z(), toe0.z(),
                  1e-12);
      EXPECT_LT((CalcBodyWorldOrientation(model, q, lift.foot, false) - foot0).norm(), 1e-12);
      EXPECT_NEAR(q[c.lumbar2] - q[c.lumbar1], start[c.lumbar2] - start[c.lumbar1], 1e-15);
      if (phase < 2) {
        for (int i : {c.box_x, c.box_z, c.box_pitch})
          EXPECT_EQ(q[i], start[i]) << "box coordinate " << i;
      } else {
        const Vector3d grip = CalcBodyToBaseCoordinates(model, q, lift.hand, points::grip, false);
        const Vector3d handle =
            CalcBodyToBaseCoordinates(model, q, lift.box, points::box_handle, false);
        EXPECT_LT((grip - handle).norm(), 1e-12);
        EXPECT_LT((CalcBodyWorldOrientation(model, q, lift.hand, false) -
                   CalcBodyWorldOrientation(model, q, lift.box, false))
                      .norm(),
                  1e-12);
      }
      // Rates: every eliminated velocity row (feet, box or weld, coupling) is zero.
      PhaseConstraints pc = lift.constraints(static_cast<Phase>(phase + 1), false, 1., true);
      VectorNd err = VectorNd::Zero(pc.set.size());
      CalcConstraintsVelocityError(model, q, qdot, pc.set, err, true);
      std::vector<int> rows = {pc.rows.heel_x, pc.rows.heel_z, pc.rows.toe_z,
                               pc.rows.lumbar_coupling};
      if (phase < 2)
        rows.insert(rows.end(), {pc.rows.box_com_x, pc.rows.box_com_z, pc.rows.box_bottom_x});
      else
        rows.insert(rows.end(), {pc.rows.hand_weld, pc.rows.hand_weld + 1, pc.rows.hand_weld + 2});
      if (lift.hasExo())
        for (int weld : pc.rows.exo_weld)
          rows.insert(rows.end(), {weld, weld + 1, weld + 2});
      for (int r : rows)
        EXPECT_LT(std::fabs(err[r]), 1e-12) << "phase " << phase << " row " << r;
      // The exo welds are closed at position level too.
      if (lift.hasExo()) {
        VectorNd position_err = VectorNd::Zero(pc.set.size());
        CalcConstraintsPositionError(model, q, pc.set, position_err, true);
        for (int weld : pc.rows.exo_weld)
          for (int k = 0; k < 3; ++k)
            EXPECT_LT(std::fabs(position_err[weld + k]), 1e-12) << "phase " << phase;
      }
    }
  }
}

// Integrating the reduced ODE and the full constrained model of the spec from
// the same state gives the same motion and the same constraint forces.
TEST_P(CompactLiftCases, ReducedMotionAndForcesAreTheFullModels) {
  CompactLiftSystem compact(GetParam(), {2, 2, 2});
  LiftShootingSystem full(GetParam(), {2, 2, 2});
  const int n = static_cast<int>(full.model().dofCount());
  ocp::Rkf45Options options;
  options.absolute_tolerance = options.relative_tolerance = 1e-11;
  const auto ignore = [](double, const VectorNd&) {};
  for (int phase = 0; phase < 3; ++phase) {
    VectorNd u = VectorNd::Zero(full.controlSize());
    for (int k = 0; k < u.size(); ++k)
      u[k] = 0.3 + 0.2 * std::sin(2. * k + phase);
    VectorNd xr = reducedTestState(compact, phase);
    VectorNd x = compact.fullState(phase, xr);
    ocp::integrateRkf45(
        [&](double, const VectorNd& s, VectorNd& sdot) { compact.dynamics(phase, s, u, sdot); }, 0.,
        0.25, xr, options, ignore);
    ocp::integrateRkf45(
        [&](double, const VectorNd& s, VectorNd& sdot) { full.dynamics(phase, s, u, sdot); }, 0.,
        0.25, x, options, ignore);
    const VectorNd x_from_reduced = compact.fullState(phase, xr);
    EXPECT_LT((compact.reducedState(x) - xr).cwiseAbs().maxCoeff(), 1e-9) << "phase " << phase;
    // The dependent coordinates (pelvis, box, lumbar 2) too: the full model
    // keeps its constraints to the integration accuracy.
    EXPECT_LT((x_from_reduced - x).cwiseAbs().maxCoeff(), 1e-9) << "phase " << phase;
    const LiftNodeState a = full.evaluateNode(phase, x, u);
    const LiftNodeState b = full.evaluateNode(phase, x_from_reduced, u);
    EXPECT_LT((a.lambda - b.lambda).cwiseAbs().maxCoeff(), 1e-7 * (1. + a.lambda.norm()))
        << "phase " << phase;
    EXPECT_NEAR(a.forces.heel.fz, b.forces.heel.fz, 1e-6);
    EXPECT_NEAR(a.forces.toe_z, b.forces.toe_z, 1e-6);
    EXPECT_NEAR(a.forces.hand_weld.fz, b.forces.hand_weld.fz, 1e-6);
    for (int w = 0; w < 3; ++w)
      EXPECT_NEAR(a.forces.exo_interaction[w].fx, b.forces.exo_interaction[w].fx, 1e-6);
    ASSERT_EQ(x.size(), 2 * n);
  }
}

TEST_P(CompactLiftCases, DynamicsJacobianMatchesCentralDifferences) {
  CompactLiftSystem compact(GetParam(), {2, 2, 2});
  ASSERT_EQ(compact.stateSize(), 16);
  const VectorNd u = VectorNd::Constant(compact.controlSize(), 0.2);
  for (int phase = 0; phase < 3; ++phase)
    sinew_test::expectDynamicsJacobianMatchesCentralDifferences(
        compact, phase, reducedTestState(compact, 5 + phase), u, 3, 1);
}

TEST_P(CompactLiftCases, NodeConstraintJacobianMatchesCentralDifferences) {
  CompactLiftSystem compact(GetParam(), {2, 2, 2});
  LiftOcpSettings settings;
  settings.intervals = {2, 2, 2};
  ocp::MultipleShootingProblem problem(compact, liftPhases(settings));
  const VectorNd u = VectorNd::Constant(compact.controlSize(), 0.3);
  for (int k = 0; k < problem.nodeCount(); ++k)
    sinew_test::expectNodeJacobianMatchesCentralDifferences(
        compact, problem.nodeInfo(k, {1.5, 0.72, 1.344}), reducedTestState(compact, 5 + k), u);
}

INSTANTIATE_TEST_SUITE_P(CompactLiftOcp, CompactLiftCases,
                         ::testing::Values(Case::HumanOnly, Case::WithExo),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param == Case::HumanOnly ? "human" : "exo");
                         });

TEST(CompactLiftOcp, RowsAndVariables) {
  LiftOcpSettings settings;
  settings.intervals = kCompactIntervals;
  const CompactLiftSystem compact(Case::HumanOnly, settings.intervals);
  const LiftShootingSystem full(Case::HumanOnly, settings.intervals);
  ocp::MultipleShootingProblem problem(compact, liftPhases(settings));
  EXPECT_EQ(problem.variableCount(), 17 * 16 + 17 * 18 + 2);  // 580
  const std::vector<double> durations = {1.5, 0.72, 1.344};
  const auto rows = [&](const ocp::ShootingSystem& s, int node) {
    return s.nodeConstraintCount(problem.nodeInfo(node, durations));
  };
  // Start: 8 coordinates and 8 rates instead of 15 + 15; end: 8 joint rates instead of 9.
  EXPECT_EQ(rows(compact, 0), rows(full, 0) - 14);
  for (int node : {3, 6, 8, 10, 13})
    EXPECT_EQ(rows(compact, node), rows(full, node)) << node;
  EXPECT_EQ(rows(compact, 16), rows(full, 16) - 1);
  // Lumbar 1's range also keeps lumbar 2 = lumbar 1 + offset within its own.
  VectorNd lower, upper;
  compact.stateBounds(problem.nodeInfo(3, durations), lower, upper);
  const VectorNd start = full.model().startPose();
  const Coordinates& c = full.model().coordinates();
  const double offset = start[c.lumbar2] - start[c.lumbar1];
  EXPECT_NEAR(upper[3], 0.497419 - offset, 1e-12);
  EXPECT_NEAR(lower[3], -0.261799, 1e-12);
  // With the exo: the same 16 states, two motor commands more, and no weld rows at the start.
  const CompactLiftSystem compact_exo(Case::WithExo, settings.intervals);
  const LiftShootingSystem full_exo(Case::WithExo, settings.intervals);
  ocp::MultipleShootingProblem exo_problem(compact_exo, liftPhases(settings));
  EXPECT_EQ(exo_problem.variableCount(), 17 * 16 + 17 * 20 + 2);  // 614
  // Start: 8 of 15 coordinates, no weld errors (9), 8 of 24 rates.
  EXPECT_EQ(rows(compact_exo, 0), rows(full_exo, 0) - 7 - 9 - 16);
  EXPECT_EQ(rows(compact_exo, 8), rows(full_exo, 8));
}

TEST(CompactLiftOcp, RefusesWhatItCannotReduce) {
  using sinew_test::errorMessage;
  LiftFormulation nodes;
  nodes.lumbar_coupling_in_dynamics = false;
  EXPECT_NE(errorMessage([&] {
              CompactLiftSystem(Case::HumanOnly, {2, 2, 2}, nodes);
            }).find("--lumbar-coupling nodes"),
            std::string::npos);
  CompactLiftSystem compact(Case::HumanOnly, {2, 2, 2});
  EXPECT_NE(errorMessage([&] {
              compact.fullState(0, VectorNd::Zero(30));
            }).find("expected a reduced state of size 16, got 30"),
            std::string::npos);
  EXPECT_NE(errorMessage([&] {
              compact.fullState(3, VectorNd::Zero(16));
            }).find("phase 3 does not exist"),
            std::string::npos);
  EXPECT_NE(errorMessage([&] {
              compact.reducedState(VectorNd::Zero(16));
            }).find("expected a full state of size 30, got 16"),
            std::string::npos);
  VectorNd xdot;
  EXPECT_NE(errorMessage([&] {
              compact.dynamics(0, VectorNd::Zero(15), VectorNd::Zero(18), xdot);
            }).find("expected a reduced state of size 16"),
            std::string::npos);
}

}  // namespace
