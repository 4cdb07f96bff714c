// Seeding and reading Eigen::AutoDiffScalar vectors in the derivative tests.
#ifndef SINEW_TEST_AUTODIFF_HELPERS_H
#define SINEW_TEST_AUTODIFF_HELPERS_H

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <rbdl/rbdl.h>

namespace sinew_test {

typedef Eigen::AutoDiffScalar<Eigen::VectorXd> AD;
typedef Eigen::Matrix<AD, Eigen::Dynamic, 1> VectorAD;

/// x as AD variables number offset .. offset + size - 1 of n_vars.
inline VectorAD seed(const RigidBodyDynamics::Math::VectorNd& x, int n_vars, int offset) {
  VectorAD out(x.size());
  for (int k = 0; k < x.size(); ++k)
    out[k] = AD(x[k], n_vars, offset + k);
  return out;
}

/// x as AD constants: zero derivative vectors of the full size, so every
/// scalar in the computation carries coherent derivative sizes.
inline VectorAD constant(const RigidBodyDynamics::Math::VectorNd& x, int n_vars) {
  VectorAD out(x.size());
  for (int k = 0; k < x.size(); ++k)
    out[k] = AD(x[k], Eigen::VectorXd::Zero(n_vars));
  return out;
}

/// Jacobian rows of an AD vector.
inline RigidBodyDynamics::Math::MatrixNd jacobian(const VectorAD& y, int n_vars) {
  RigidBodyDynamics::Math::MatrixNd J = RigidBodyDynamics::Math::MatrixNd::Zero(y.size(), n_vars);
  for (int r = 0; r < y.size(); ++r)
    if (y[r].derivatives().size() == n_vars) J.row(r) = y[r].derivatives().transpose();
  return J;
}

}  // namespace sinew_test

#endif
