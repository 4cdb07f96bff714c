// Central-difference check of a shooting system's dynamics Jacobian.
#ifndef SINEW_TEST_LIFT_JACOBIAN_CHECK_H
#define SINEW_TEST_LIFT_JACOBIAN_CHECK_H

#include <gtest/gtest.h>
#include <ocp/multiple_shooting.h>

namespace sinew_test {

/// Expects B's columns (every control_stride-th) within 1e-5 and A's columns
/// (every state_stride-th) within 1e-4 of central differences of dynamics()
/// (step 1e-6), relative to 1 + the column's norm.
inline void expectDynamicsJacobianMatchesCentralDifferences(sinew::ocp::ShootingSystem& system,
                                                            int phase,
                                                            const sinew::ocp::VectorNd& x,
                                                            const sinew::ocp::VectorNd& u,
                                                            int control_stride, int state_stride) {
  using sinew::ocp::MatrixNd;
  using sinew::ocp::VectorNd;
  MatrixNd A, B;
  VectorNd xdot, f, plus, minus;
  system.dynamicsJacobian(phase, x, u, xdot, A, B);
  system.dynamics(phase, x, u, f);
  EXPECT_LT((f - xdot).norm(), 1e-12 * (1. + f.norm())) << "phase " << phase;
  const auto difference = [&](const VectorNd& xp, const VectorNd& up, const VectorNd& xm,
                              const VectorNd& um) {
    system.dynamics(phase, xp, up, plus);
    system.dynamics(phase, xm, um, minus);
    return VectorNd((plus - minus) / 2e-6);
  };
  for (Eigen::Index k = 0; k < u.size(); k += control_stride) {
    VectorNd up = u, um = u;
    up[k] += 1e-6, um[k] -= 1e-6;
    EXPECT_LT((difference(x, up, x, um) - B.col(k)).cwiseAbs().maxCoeff(),
              1e-5 * (1. + B.col(k).norm()))
        << "phase " << phase << " control " << k;
  }
  for (Eigen::Index j = 0; j < x.size(); j += state_stride) {
    VectorNd xp = x, xm = x;
    xp[j] += 1e-6, xm[j] -= 1e-6;
    EXPECT_LT((difference(xp, u, xm, u) - A.col(j)).cwiseAbs().maxCoeff(),
              1e-4 * (1. + A.col(j).norm()))
        << "phase " << phase << " state " << j;
  }
}

}  // namespace sinew_test

#endif
