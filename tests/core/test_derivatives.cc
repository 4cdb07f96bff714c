// Analytic derivatives of RNEA and forward dynamics (rbdl/Derivatives.h):
// against the automatic-differentiation derivatives of the templated
// algorithms (to 1e-9) and, for quaternion joints, against central
// differences along the body-frame rotation; bad input.
#include <rbdl/Derivatives.h>
#include <rbdl/tpl/DynamicsTpl.h>
#include <rbdl/tpl/KinematicsTpl.h>

#include "autodiff_helpers.h"
#include "test_helpers.h"

using namespace sinew_test;

namespace {

double relativeError(const MatrixNd& value, const MatrixNd& reference) {
  return (value - reference).cwiseAbs().maxCoeff() / (1. + reference.cwiseAbs().maxCoeff());
}

/// Trees of every joint kind with a constant motion subspace and without a
/// quaternion (those need the tangent-space check below).
std::vector<std::pair<std::string, Model> > coordinateModels() {
  std::vector<std::pair<std::string, Model> > models;
  TreeOptions options;
  options.kinds = {JointKind::RevoluteX,      JointKind::RevoluteY, JointKind::RevoluteZ,
                   JointKind::Revolute,       JointKind::Prismatic, JointKind::Emulated2,
                   JointKind::TranslationXYZ, JointKind::Emulated3, JointKind::Emulated6,
                   JointKind::Fixed};
  for (unsigned int s = 1; s <= 3; ++s) {
    options.bodies = 9;
    options.branched = true;
    models.emplace_back("tree_seed" + std::to_string(s), randomTree(300 + s, options));
    options.branched = false;
    options.bodies = 6;
    models.emplace_back("chain_seed" + std::to_string(s), randomTree(400 + s, options));
  }
  return models;
}

std::vector<SpatialVector> randomForces(const Model& model, std::mt19937& rng) {
  std::vector<SpatialVector> f(model.mBodies.size(), SpatialVector::Zero());
  for (auto& fi : f)
    fi = SpatialVector(randomVector(6, rng, 3.0));
  return f;
}

TEST(Derivatives, InverseDynamicsMatchesAutomaticDifferentiation) {
  for (const auto& named : coordinateModels()) {
    const Model& model = named.second;
    const int n = static_cast<int>(model.qdot_size);
    std::mt19937 rng(7);
    for (bool with_forces : {false, true}) {
      const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng, 2.),
                     qdd = randomVector(n, rng, 3.);
      const std::vector<SpatialVector> f_ext = randomForces(model, rng);
      DataTpl<AD> data_ad(model);
      VectorAD tau_ad(n);
      std::vector<SpatialVectorTpl<AD> > f_ext_ad;
      for (const SpatialVector& f : f_ext)
        f_ext_ad.push_back(SpatialVectorTpl<AD>(constant(f, 2 * n)));
      InverseDynamics<AD>(model, data_ad, seed(q, 2 * n, 0), seed(qd, 2 * n, n),
                          constant(qdd, 2 * n), tau_ad, with_forces ? &f_ext_ad : nullptr);
      const MatrixNd J = jacobian(tau_ad, 2 * n);

      Data data(model);
      MatrixNd dq, dqd;
      InverseDynamicsDerivatives(model, data, q, qd, qdd, dq, dqd, with_forces ? &f_ext : nullptr);
      EXPECT_LT(relativeError(dq, J.leftCols(n)), 1e-9) << named.first << " d/dq";
      EXPECT_LT(relativeError(dqd, J.rightCols(n)), 1e-9) << named.first << " d/dqdot";
    }
  }
}

TEST(Derivatives, ForwardDynamicsMatchesAutomaticDifferentiation) {
  for (const auto& named : coordinateModels()) {
    const Model& model = named.second;
    const int n = static_cast<int>(model.qdot_size);
    std::mt19937 rng(11);
    const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng, 2.),
                   tau = randomVector(n, rng, 5.);
    DataTpl<AD> data_ad(model);
    VectorAD qdd_ad(n);
    ForwardDynamics<AD>(model, data_ad, seed(q, 3 * n, 0), seed(qd, 3 * n, n),
                        seed(tau, 3 * n, 2 * n), qdd_ad);
    const MatrixNd J = jacobian(qdd_ad, 3 * n);

    Data data(model);
    VectorNd qdd;
    MatrixNd dq, dqd, dtau;
    ForwardDynamicsDerivatives(model, data, q, qd, tau, qdd, dq, dqd, dtau);
    for (int k = 0; k < n; ++k)
      EXPECT_NEAR(qdd[k], qdd_ad[k].value(), 1e-10 * (1. + std::fabs(qdd[k])));
    EXPECT_LT(relativeError(dq, J.leftCols(n)), 1e-9) << named.first << " d/dq";
    EXPECT_LT(relativeError(dqd, J.middleCols(n, n)), 1e-9) << named.first << " d/dqdot";
    EXPECT_LT(relativeError(dtau, J.rightCols(n)), 1e-9) << named.first << " d/dtau";
  }
}

// Spherical joints and floating bases: q moves along the body-frame rotation
// vector, so the reference is a central difference of q "plus" h e_k.
TEST(Derivatives, QuaternionJointsMatchTangentCentralDifferences) {
  TreeOptions options;
  options.bodies = 7;
  options.floating_base = true;
  options.kinds = {JointKind::Spherical, JointKind::Revolute, JointKind::Prismatic,
                   JointKind::TranslationXYZ, JointKind::RevoluteY};
  for (unsigned int s = 1; s <= 3; ++s) {
    const Model model = randomTree(500 + s, options);
    const int n = static_cast<int>(model.qdot_size);
    std::mt19937 rng(s);
    const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng, 2.),
                   qdd = randomVector(n, rng, 3.), tau = randomVector(n, rng, 5.);
    Data data(model);
    MatrixNd dq, dqd;
    InverseDynamicsDerivatives(model, data, q, qd, qdd, dq, dqd);
    VectorNd qdd_fd;
    MatrixNd fq, fqd, ftau;
    ForwardDynamicsDerivatives(model, data, q, qd, tau, qdd_fd, fq, fqd, ftau);
    const double h = 1e-6;
    MatrixNd dq_ref(n, n), fq_ref(n, n), dqd_ref(n, n), fqd_ref(n, n);
    for (int k = 0; k < n; ++k) {
      const VectorNd e = VectorNd::Unit(n, k);
      const VectorNd qp = integrate(model, q, e, h), qm = integrate(model, q, e, -h);
      VectorNd tp(n), tm(n), ap(n), am(n);
      InverseDynamics(model, data, qp, qd, qdd, tp);
      InverseDynamics(model, data, qm, qd, qdd, tm);
      dq_ref.col(k) = (tp - tm) / (2. * h);
      ForwardDynamics(model, data, qp, qd, tau, ap);
      ForwardDynamics(model, data, qm, qd, tau, am);
      fq_ref.col(k) = (ap - am) / (2. * h);
      InverseDynamics(model, data, q, VectorNd(qd + h * e), qdd, tp);
      InverseDynamics(model, data, q, VectorNd(qd - h * e), qdd, tm);
      dqd_ref.col(k) = (tp - tm) / (2. * h);
      ForwardDynamics(model, data, q, VectorNd(qd + h * e), tau, ap);
      ForwardDynamics(model, data, q, VectorNd(qd - h * e), tau, am);
      fqd_ref.col(k) = (ap - am) / (2. * h);
    }
    EXPECT_LT(relativeError(dqd, dqd_ref), 1e-7) << "seed " << s;
    EXPECT_LT(relativeError(fqd, fqd_ref), 1e-7) << "seed " << s;
    EXPECT_LT(relativeError(dq, dq_ref), 1e-7) << "seed " << s;
    EXPECT_LT(relativeError(fq, fq_ref), 1e-7) << "seed " << s;
  }
}

// Every body (a fixed one too) and a point off its origin, against AD of the
// templated CalcPointVelocity / CalcPointAcceleration in (q, qdot, qddot).
TEST(Derivatives, PointAccelerationMatchesAutomaticDifferentiation) {
  for (const auto& named : coordinateModels()) {
    const Model& model = named.second;
    const int n = static_cast<int>(model.qdot_size), vars = 3 * n;
    std::mt19937 rng(13);
    const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng, 2.),
                   qdd = randomVector(n, rng, 3.);
    std::vector<unsigned int> bodies;
    for (unsigned int b = 1; b < model.mBodies.size(); ++b)
      bodies.push_back(b);
    for (unsigned int f = 0; f < model.mFixedBodies.size(); ++f)
      bodies.push_back(model.fixed_body_discriminator + f);
    for (unsigned int body : bodies) {
      const Vector3d point(randomVector(3, rng, 0.5));
      DataTpl<AD> data_ad(model);
      const VectorAD q_ad = seed(q, vars, 0), qd_ad = seed(qd, vars, n),
                     qdd_ad = seed(qdd, vars, 2 * n);
      const Eigen::Matrix<AD, 3, 1> point_ad = constant(point, vars);
      const VectorAD v_ad = CalcPointVelocity<AD>(model, data_ad, q_ad, qd_ad, body, point_ad);
      const VectorAD a_ad =
          CalcPointAcceleration<AD>(model, data_ad, q_ad, qd_ad, qdd_ad, body, point_ad);
      const MatrixNd Jv = jacobian(v_ad, vars), Ja = jacobian(a_ad, vars);

      Data data(model);
      MatrixNd dv_dq, da_dq, da_dqd, J = MatrixNd::Zero(3, n);
      CalcPointAccelerationDerivatives(model, data, q, qd, qdd, body, point, dv_dq, da_dq, da_dqd);
      CalcPointJacobian<double>(model, data, q, body, point, J, true);
      const std::string where = named.first + " body " + std::to_string(body);
      EXPECT_LT(relativeError(dv_dq, Jv.leftCols(n)), 1e-9) << where << " dv/dq";
      EXPECT_LT(relativeError(J, Jv.middleCols(n, n)), 1e-9) << where << " dv/dqdot";
      EXPECT_LT(relativeError(da_dq, Ja.leftCols(n)), 1e-9) << where << " da/dq";
      EXPECT_LT(relativeError(da_dqd, Ja.middleCols(n, n)), 1e-9) << where << " da/dqdot";
      EXPECT_LT(relativeError(J, Ja.rightCols(n)), 1e-9) << where << " da/dqddot";
    }
  }
  const Model model = coordinateModels().front().second;
  Data data(model);
  const VectorNd z = VectorNd::Zero(model.qdot_size);
  MatrixNd a, b, c;
  EXPECT_ERROR(
      CalcPointAccelerationDerivatives(model, data, z, z, z, 999, Vector3d::Zero(), a, b, c),
      Errors::RBDLError, "CalcPointAccelerationDerivatives", "999");
  EXPECT_ERROR(CalcPointAccelerationDerivatives(model, data, z, VectorNd::Zero(1), z, 1,
                                                Vector3d::Zero(), a, b, c),
               Errors::RBDLSizeMismatchError, "CalcPointAccelerationDerivatives");
}

TEST(Derivatives, RbdlFormEqualsDataForm) {
  Model model = coordinateModels().front().second;
  const int n = static_cast<int>(model.qdot_size);
  std::mt19937 rng(3);
  const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng), qdd = randomVector(n, rng);
  Data data(model);
  MatrixNd a_q, a_qd, b_q, b_qd;
  InverseDynamicsDerivatives(model, data, q, qd, qdd, a_q, a_qd);
  InverseDynamicsDerivatives(model, q, qd, qdd, b_q, b_qd);
  EXPECT_LT(relativeError(b_q, a_q), 1e-15);
  EXPECT_LT(relativeError(b_qd, a_qd), 1e-15);
}

TEST(Derivatives, BadInputNamesTheProblem) {
  Model model = coordinateModels().front().second;
  const int n = static_cast<int>(model.qdot_size);
  MatrixNd dq, dqd, dtau;
  VectorNd qdd;
  const VectorNd zero = VectorNd::Zero(n);
  EXPECT_ERROR(InverseDynamicsDerivatives(model, VectorNd::Zero(n + 1), zero, zero, dq, dqd),
               Errors::RBDLSizeMismatchError, "InverseDynamicsDerivatives");
  VectorNd nan = zero;
  nan[0] = std::nan("");
  EXPECT_ERROR(ForwardDynamicsDerivatives(model, zero, nan, zero, qdd, dq, dqd, dtau),
               Errors::RBDLError, "QDot");
  TreeOptions euler;
  euler.bodies = 2;
  euler.kinds = {JointKind::EulerZYX};
  Model euler_model = randomTree(1, euler);
  const VectorNd z2 = VectorNd::Zero(euler_model.qdot_size);
  EXPECT_ERROR(InverseDynamicsDerivatives(euler_model, z2, z2, z2, dq, dqd),
               Errors::RBDLMissingImplementationError, "body 1 ('body0')", "EulerZYX");
  Model helical;
  helical.AddBody(0, SpatialTransform(), Joint(SpatialVector(0., 0., 1., 0.1, 0., 0.)),
                  Body(1., Vector3d(0.1, 0., 0.), Vector3d(0.1, 0.1, 0.1)), "screw");
  const VectorNd z1 = VectorNd::Zero(1);
  EXPECT_ERROR(InverseDynamicsDerivatives(helical, z1, z1, z1, dq, dqd),
               Errors::RBDLMissingImplementationError, "'screw'", "Helical");
}

}  // namespace
