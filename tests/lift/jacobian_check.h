// Central-difference check of a shooting system's dynamics Jacobian.
#ifndef SINEW_TEST_LIFT_JACOBIAN_CHECK_H
#define SINEW_TEST_LIFT_JACOBIAN_CHECK_H

#include <gtest/gtest.h>
#include <ocp/multiple_shooting.h>

namespace sinew_test {

/// Expects B's columns (every control_stride-th) and A's columns (every
/// state_stride-th) within 1e-6 of fourth-order central differences of dynamics()
/// (step 1e-4: truncation about h^4, well below the round-off of the KKT solve,
/// which the plain central difference at 1e-6 amplifies to 1e-5), relative to 1 +
/// the column's norm. The exact Jacobian meets it; one term of it left out does not.
inline void expectDynamicsJacobianMatchesCentralDifferences(sinew::ocp::ShootingSystem& system,
                                                            int phase,
                                                            const sinew::ocp::VectorNd& x,
                                                            const sinew::ocp::VectorNd& u,
                                                            int control_stride, int state_stride) {
  using sinew::ocp::MatrixNd;
  using sinew::ocp::VectorNd;
  MatrixNd A, B;
  VectorNd xdot, f, value;
  system.dynamicsJacobian(phase, x, u, xdot, A, B);
  system.dynamics(phase, x, u, f);
  EXPECT_LT((f - xdot).norm(), 1e-12 * (1. + f.norm())) << "phase " << phase;
  constexpr double h = 1e-4;
  // d/ds dynamics(x + s dx, u + s du) at s = 0 with the five-point stencil.
  const auto derivative = [&](Eigen::Index index, bool state) {
    VectorNd sum = VectorNd::Zero(x.size());
    const double weights[4] = {1., -8., 8., -1.}, steps[4] = {-2. * h, -h, h, 2. * h};
    for (int s = 0; s < 4; ++s) {
      VectorNd xs = x, us = u;
      (state ? xs[index] : us[index]) += steps[s];
      system.dynamics(phase, xs, us, value);
      sum += weights[s] * value;
    }
    return VectorNd(sum / (12. * h));
  };
  for (Eigen::Index k = 0; k < u.size(); k += control_stride)
    EXPECT_LT((derivative(k, false) - B.col(k)).cwiseAbs().maxCoeff(),
              1e-6 * (1. + B.col(k).norm()))
        << "phase " << phase << " control " << k;
  for (Eigen::Index j = 0; j < x.size(); j += state_stride)
    EXPECT_LT((derivative(j, true) - A.col(j)).cwiseAbs().maxCoeff(), 1e-6 * (1. + A.col(j).norm()))
        << "phase " << phase << " state " << j;
}

/// Expects nodeConstraintJacobian's value to equal nodeConstraints and its three
/// derivatives (x, u, and node time / phase start / phase duration) within 1e-6 of
/// fourth-order central differences of nodeConstraints (step 1e-4), relative to 1 + the
/// column's norm.
inline void expectNodeJacobianMatchesCentralDifferences(sinew::ocp::ShootingSystem& system,
                                                        const sinew::ocp::NodeInfo& node,
                                                        const sinew::ocp::VectorNd& x,
                                                        const sinew::ocp::VectorNd& u) {
  using sinew::ocp::MatrixNd;
  using sinew::ocp::NodeInfo;
  using sinew::ocp::VectorNd;
  VectorNd c, reference, value;
  MatrixNd dc_dx, dc_du, dc_dtime;
  system.nodeConstraintJacobian(node, x, u, c, dc_dx, dc_du, dc_dtime);
  system.nodeConstraints(node, x, u, reference);
  ASSERT_EQ(c.size(), reference.size()) << "node " << node.node;
  EXPECT_LT((c - reference).cwiseAbs().maxCoeff(), 1e-12 * (1. + reference.norm()))
      << "node " << node.node;
  constexpr double h = 1e-4;
  const double weights[4] = {1., -8., 8., -1.}, steps[4] = {-2. * h, -h, h, 2. * h};
  // column 0..nx-1: x, then u, then the three times.
  const auto derivative = [&](Eigen::Index column) {
    VectorNd sum = VectorNd::Zero(c.size());
    for (int s = 0; s < 4; ++s) {
      VectorNd xs = x, us = u;
      NodeInfo shifted = node;
      double* const times[3] = {&shifted.time, &shifted.phase_start, &shifted.phase_duration};
      if (column < x.size())
        xs[column] += steps[s];
      else if (column < x.size() + u.size())
        us[column - x.size()] += steps[s];
      else
        *times[column - x.size() - u.size()] += steps[s];
      system.nodeConstraints(shifted, xs, us, value);
      sum += weights[s] * value;
    }
    return VectorNd(sum / (12. * h));
  };
  MatrixNd exact(c.size(), x.size() + u.size() + 3);
  exact << dc_dx, dc_du, dc_dtime;
  for (Eigen::Index j = 0; j < exact.cols(); ++j)
    EXPECT_LT((derivative(j) - exact.col(j)).cwiseAbs().maxCoeff(),
              1e-6 * (1. + exact.col(j).norm()))
        << "node " << node.node << " column " << j;
}

}  // namespace sinew_test

#endif
