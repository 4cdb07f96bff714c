// The lift study's OCP (examples/lift/lift_ocp.h): constraint rows per node
// (lift-model.md §7.3), the dynamics Jacobian, the initial guess (§7.7).
#include "lift/lift_ocp.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sinew::lift;
using namespace sinew;

namespace {

TEST(LiftOcp, RowsPerNodeFollowTheSpec) {
  LiftOcpSettings settings;  // 15 / 12 / 15 intervals, 43 nodes
  const LiftShootingSystem human(Case::HumanOnly, settings.intervals);
  ocp::MultipleShootingProblem problem(human, liftPhases(settings));
  ASSERT_EQ(problem.nodeCount(), 43);
  EXPECT_EQ(problem.variableCount(), 43 * 30 + 43 * 18 + 2);  // §8: 2066
  std::vector<double> durations = {1.5, 0.72, 1.344};
  const auto rows = [&](int node) {
    return human.nodeConstraintCount(problem.nodeInfo(node, durations));
  };
  EXPECT_EQ(rows(0), 15 + 15 + 4);         // (b): pose, velocities, feet
  EXPECT_EQ(rows(5), 1 + 4);               // (a) phase 1: lumbar coupling, feet
  EXPECT_EQ(rows(15), 6 + 1 + 4 + 2 + 3);  // (c) + (a) phase 2 incl. the hand rows
  EXPECT_EQ(rows(20), 1 + 4 + 2 + 3);
  EXPECT_EQ(rows(27), 3 + 1 + 4 + 2);  // (d) + (a) phase 3
  EXPECT_EQ(rows(42), 3 + 9 + 4 + 2);  // (e)
  const LiftShootingSystem exo(Case::WithExo, settings.intervals);
  EXPECT_EQ(exo.nodeConstraintCount(problem.nodeInfo(0, durations)), 15 + 9 + 24 + 4);
  // The ramp of the hand force: 0 at the start of phase 2, the box weight at its end.
  VectorNd lower, upper;
  human.nodeConstraintBounds(problem.nodeInfo(15, durations), lower, upper);
  EXPECT_EQ(lower.size(), rows(15));
}

TEST(LiftOcp, DynamicsJacobianMatchesCentralDifferences) {
  LiftShootingSystem exo(Case::WithExo, {2, 2, 2});
  const int n = 24;
  VectorNd x = VectorNd::Zero(2 * n), u = VectorNd::Constant(20, 0.2), xdot;
  x.head(n) = exo.model().startPose();
  for (int i = 0; i < n; ++i)
    x[n + i] = 0.1 * std::sin(1. + i);
  u[18] = 0.3, u[19] = -0.4;
  for (int phase = 0; phase < 3; ++phase) {
    MatrixNd A, B;
    exo.dynamicsJacobian(phase, x, u, xdot, A, B);
    VectorNd plus, minus;
    for (int k = 0; k < 20; ++k) {
      VectorNd up = u, um = u;
      up[k] += 1e-6, um[k] -= 1e-6;
      exo.dynamics(phase, x, up, plus);
      exo.dynamics(phase, x, um, minus);
      EXPECT_LT(((plus - minus) / 2e-6 - B.col(k)).cwiseAbs().maxCoeff(),
                1e-5 * (1. + B.col(k).norm()))
          << "phase " << phase << " control " << k;
    }
    for (int j = 0; j < 2 * n; j += 5) {
      VectorNd xp = x, xm = x;
      xp[j] += 1e-6, xm[j] -= 1e-6;
      exo.dynamics(phase, xp, u, plus);
      exo.dynamics(phase, xm, u, minus);
      EXPECT_LT(((plus - minus) / 2e-6 - A.col(j)).cwiseAbs().maxCoeff(),
                1e-4 * (1. + A.col(j).norm()))
          << "phase " << phase << " state " << j;
    }
  }
}

TEST(LiftOcp, InitialGuessInterpolatesTheRecordedEvents) {
  LiftOcpSettings settings;
  const LiftShootingSystem human(Case::HumanOnly, settings.intervals);
  ocp::MultipleShootingProblem problem(human, liftPhases(settings));
  const ocp::ShootingTrajectory guess = liftInitialGuess(problem, human.model());
  const Coordinates& c = human.model().coordinates();
  EXPECT_NEAR(guess.states[0][c.hip], -0.28877, 1e-12);    // start
  EXPECT_NEAR(guess.states[15][c.hip], -2.0861, 1e-12);    // touch at the start of phase 2
  EXPECT_NEAR(guess.states[27][c.hip], -2.0913, 1e-12);    // off-ground at the start of phase 3
  EXPECT_NEAR(guess.states[42][c.knee], 0.062030, 1e-12);  // end
  EXPECT_EQ(guess.controls[10][3], 0.1);
  EXPECT_EQ(guess.states[20][15 + c.hip], 0.);  // velocities 0
}

}  // namespace
