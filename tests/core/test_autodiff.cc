// The algorithms instantiated for Eigen::AutoDiffScalar: exact derivatives of
// ABA, RNEA and CRBA, checked against central differences of the double build.
#include <rbdl/tpl/DynamicsTpl.h>

#include "autodiff_helpers.h"
#include "test_helpers.h"

using namespace sinew_test;

namespace {

Model derivativeTestModel(unsigned int seed_value) {
  TreeOptions options;
  options.bodies = 7;
  options.kinds = {JointKind::RevoluteX,      JointKind::Revolute,  JointKind::Prismatic,
                   JointKind::Helical,        JointKind::EulerZYX,  JointKind::EulerYXZ,
                   JointKind::TranslationXYZ, JointKind::Emulated2, JointKind::Fixed};
  return randomTree(seed_value, options);
}

/// ABA<AD>'s derivatives with respect to q, qdot and tau against central
/// differences of the double ABA.
void expectAbaDerivativesMatchCentralDifferences(const Model& model, unsigned int s) {
  const int n = static_cast<int>(model.qdot_size);
  std::mt19937 rng(s);
  const VectorNd q = randomVector(n, rng), qd = randomVector(n, rng),
                 tau = randomVector(n, rng, 5.0);
  DataTpl<AD> data(model);
  VectorAD qdd_ad(n);
  ForwardDynamics<AD>(model, data, seed(q, 3 * n, 0), seed(qd, 3 * n, n), seed(tau, 3 * n, 2 * n),
                      qdd_ad);
  const MatrixNd J = jacobian(qdd_ad, 3 * n);

  Data data_d(model);
  auto aba = [&](const VectorNd& x) {
    VectorNd out(n);
    ForwardDynamics(model, data_d, VectorNd(x.segment(0, n)), VectorNd(x.segment(n, n)),
                    VectorNd(x.segment(2 * n, n)), out);
    return out;
  };
  VectorNd x(3 * n);
  x << q, qd, tau;
  const VectorNd qdd = aba(x);
  for (int k = 0; k < n; ++k)
    EXPECT_NEAR(qdd_ad[k].value(), qdd[k], 1e-12);
  const double h = 1e-6;
  for (int k = 0; k < 3 * n; ++k) {
    VectorNd xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const VectorNd fd = (aba(xp) - aba(xm)) / (2 * h);
    EXPECT_TRUE(Near(VectorNd(J.col(k)), fd, 1e-6)) << "seed " << s << " variable " << k;
  }
}

TEST(AutoDiff, AbaDerivativesMatchCentralDifferences) {
  for (unsigned int s = 1; s <= 3; ++s)
    expectAbaDerivativesMatchCentralDifferences(derivativeTestModel(s), s);
}

// Joints about -e_k (zero-pitch Helical, as URDF "-1 0 0" loads, and
// JointTypeRevolute) take the signed-axis fast paths for AD scalars too.
TEST(AutoDiff, ReversedAxisJointsAbaDerivativesMatchCentralDifferences) {
  std::mt19937 rng(17);
  Model model;
  model.gravity = Vector3d(0.2, -9.81, 0.1);
  unsigned int parent = 0;
  const Joint joints[] = {Joint(SpatialVector(0., -1., 0., 0., 0., 0.)),
                          Joint(JointTypeRevolute, Vector3d(0., 0., -1.)),
                          Joint(SpatialVector(-1., 0., 0., 0., 0., 0.)), Joint(JointTypeRevoluteY)};
  for (const Joint& joint : joints)
    parent = model.AddBody(parent, randomTransform(rng), joint, randomBody(rng));
  expectAbaDerivativesMatchCentralDifferences(model, 5);
  // CRBA<AD> values equal the double CRBA (its signed base subspace).
  const int n = static_cast<int>(model.qdot_size);
  const VectorNd q = randomVector(n, rng);
  DataTpl<AD> data(model);
  Eigen::Matrix<AD, Eigen::Dynamic, Eigen::Dynamic> H_ad =
      Eigen::Matrix<AD, Eigen::Dynamic, Eigen::Dynamic>::Zero(n, n);
  CompositeRigidBodyAlgorithm<AD>(model, data, seed(q, n, 0), H_ad);
  MatrixNd H = MatrixNd::Zero(n, n);
  Data data_d(model);
  CompositeRigidBodyAlgorithm(model, data_d, q, H);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      EXPECT_NEAR(H_ad(r, c).value(), H(r, c), 1e-12) << r << ", " << c;
}

TEST(AutoDiff, RneaAndCrbaDerivativesAreConsistent) {
  const Model model = derivativeTestModel(9);
  const int n = static_cast<int>(model.qdot_size);
  std::mt19937 rng(2);
  const VectorNd q = randomVector(n, rng), qd = randomVector(n, rng), qdd = randomVector(n, rng);
  DataTpl<AD> data(model);
  // d tau / d qdd = H(q) exactly; only qdd is a variable here.
  VectorAD tau_ad(n);
  const VectorAD q_const = constant(q, n), qd_const = constant(qd, n);
  InverseDynamics<AD>(model, data, q_const, qd_const, seed(qdd, n, 0), tau_ad);
  MatrixNd H = MatrixNd::Zero(n, n);
  Data data_d(model);
  CompositeRigidBodyAlgorithm(model, data_d, q, H);
  EXPECT_LT((jacobian(tau_ad, n) - H).norm(), 1e-12 * H.norm());
  // d H / d q_k from CRBA<AD> against central differences.
  Eigen::Matrix<AD, Eigen::Dynamic, Eigen::Dynamic> H_ad =
      Eigen::Matrix<AD, Eigen::Dynamic, Eigen::Dynamic>::Zero(n, n);
  CompositeRigidBodyAlgorithm<AD>(model, data, seed(q, n, 0), H_ad);
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    VectorNd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    MatrixNd Hp = MatrixNd::Zero(n, n), Hm = Hp;
    CompositeRigidBodyAlgorithm(model, data_d, qp, Hp);
    CompositeRigidBodyAlgorithm(model, data_d, qm, Hm);
    const MatrixNd fd = (Hp - Hm) / (2 * h);
    MatrixNd dH(n, n);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c)
        dH(r, c) = H_ad(r, c).derivatives().size() == n ? H_ad(r, c).derivatives()[k] : 0.;
    EXPECT_LT((dH - fd).norm(), 1e-6 * std::max(1.0, fd.norm())) << "q_" << k;
  }
  // RNEA derivative wrt q against central differences.
  const VectorAD qdd_const = constant(qdd, n);
  InverseDynamics<AD>(model, data, seed(q, n, 0), qd_const, qdd_const, tau_ad);
  const MatrixNd dtau_dq = jacobian(tau_ad, n);
  for (int k = 0; k < n; ++k) {
    VectorNd qp = q, qm = q, tp(n), tm(n);
    qp[k] += h;
    qm[k] -= h;
    InverseDynamics(model, data_d, qp, qd, qdd, tp);
    InverseDynamics(model, data_d, qm, qd, qdd, tm);
    EXPECT_TRUE(Near(VectorNd(dtau_dq.col(k)), VectorNd((tp - tm) / (2 * h)), 1e-6)) << "q_" << k;
  }
}

TEST(AutoDiff, PointJacobianOfAutodiffEqualsDoubleJacobian) {
  const Model model = derivativeTestModel(4);
  const int n = static_cast<int>(model.qdot_size);
  std::mt19937 rng(3);
  const VectorNd q = randomVector(n, rng);
  const unsigned int body = static_cast<unsigned int>(model.mBodies.size()) - 1;
  DataTpl<AD> data(model);
  const Eigen::Matrix<AD, 3, 1> point(AD(0.1), AD(-0.2), AD(0.3));
  const Math::Vector3Tpl<AD> p =
      CalcBodyToBaseCoordinates<AD>(model, data, seed(q, n, 0), body, point);
  VectorAD p_vec(3);
  p_vec << p[0], p[1], p[2];
  MatrixNd G = MatrixNd::Zero(3, n);
  Data data_d(model);
  CalcPointJacobian(model, data_d, q, body, Vector3d(0.1, -0.2, 0.3), G);
  EXPECT_LT((jacobian(p_vec, n) - G).norm(), 1e-12);
}

}  // namespace
