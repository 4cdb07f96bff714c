// Analytic derivatives of RNEA and forward dynamics (rbdl/Derivatives.h):
// against the automatic-differentiation derivatives of the templated
// algorithms (to 1e-9) and, for quaternion joints, against central
// differences along the body-frame rotation; bad input.
#include <rbdl/Constraints.h>
#include <rbdl/Derivatives.h>
#include <rbdl/tpl/DynamicsTpl.h>
#include <rbdl/tpl/KinematicsTpl.h>

#include "autodiff_helpers.h"
#include "test_helpers.h"

using namespace sinew_test;

namespace {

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
    for (bool with_forces : {false, true}) {
      const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng, 2.),
                     tau = randomVector(n, rng, 5.);
      const std::vector<SpatialVector> f_ext = randomForces(model, rng);
      std::vector<SpatialVectorTpl<AD> > f_ext_ad;
      for (const SpatialVector& f : f_ext)
        f_ext_ad.push_back(SpatialVectorTpl<AD>(constant(f, 3 * n)));
      DataTpl<AD> data_ad(model);
      VectorAD qdd_ad(n);
      ForwardDynamics<AD>(model, data_ad, seed(q, 3 * n, 0), seed(qd, 3 * n, n),
                          seed(tau, 3 * n, 2 * n), qdd_ad, with_forces ? &f_ext_ad : nullptr);
      const MatrixNd J = jacobian(qdd_ad, 3 * n);

      Data data(model);
      VectorNd qdd;
      MatrixNd dq, dqd, dtau;
      ForwardDynamicsDerivatives(model, data, q, qd, tau, qdd, dq, dqd, dtau,
                                 with_forces ? &f_ext : nullptr);
      for (int k = 0; k < n; ++k)
        EXPECT_NEAR(qdd[k], qdd_ad[k].value(), 1e-10 * (1. + std::fabs(qdd[k])));
      EXPECT_LT(relativeError(dq, J.leftCols(n)), 1e-9) << named.first << " d/dq";
      EXPECT_LT(relativeError(dqd, J.middleCols(n, n)), 1e-9) << named.first << " d/dqdot";
      EXPECT_LT(relativeError(dtau, J.rightCols(n)), 1e-9) << named.first << " d/dtau";
      EXPECT_LT(relativeError(dtau, MatrixNd(dtau.transpose())), 1e-15) << named.first;
    }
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
      const VectorAD v6_ad =
          CalcPointVelocity6D<AD>(model, data_ad, q_ad, qd_ad, body, point_ad, false);
      const VectorAD a6_ad =
          CalcPointAcceleration6D<AD>(model, data_ad, q_ad, qd_ad, qdd_ad, body, point_ad, false);
      const MatrixNd Jv = jacobian(v_ad, vars), Ja = jacobian(a_ad, vars);
      const MatrixNd Jv6 = jacobian(v6_ad, vars), Ja6 = jacobian(a6_ad, vars);

      Data data(model);
      MatrixNd dv_dq, da_dq, da_dqd, J = MatrixNd::Zero(3, n), J6 = MatrixNd::Zero(6, n);
      CalcPointAccelerationDerivatives(model, data, q, qd, qdd, body, point, dv_dq, da_dq, da_dqd);
      CalcPointJacobian<double>(model, data, q, body, point, J, true);
      CalcPointJacobian6D<double>(model, data, q, body, point, J6, false);
      const std::string where = named.first + " body " + std::to_string(body);
      EXPECT_LT(relativeError(dv_dq, Jv.leftCols(n)), 1e-9) << where << " dv/dq";
      EXPECT_LT(relativeError(J, Jv.middleCols(n, n)), 1e-9) << where << " dv/dqdot";
      EXPECT_LT(relativeError(da_dq, Ja.leftCols(n)), 1e-9) << where << " da/dq";
      EXPECT_LT(relativeError(da_dqd, Ja.middleCols(n, n)), 1e-9) << where << " da/dqdot";
      EXPECT_LT(relativeError(J, Ja.rightCols(n)), 1e-9) << where << " da/dqddot";
      CalcPointAcceleration6DDerivatives(model, data, q, qd, qdd, body, point, dv_dq, da_dq,
                                         da_dqd);
      EXPECT_LT(relativeError(dv_dq, Jv6.leftCols(n)), 1e-9) << where << " dv6/dq";
      EXPECT_LT(relativeError(J6, Jv6.middleCols(n, n)), 1e-9) << where << " dv6/dqdot";
      EXPECT_LT(relativeError(da_dq, Ja6.leftCols(n)), 1e-9) << where << " da6/dq";
      EXPECT_LT(relativeError(da_dqd, Ja6.middleCols(n, n)), 1e-9) << where << " da6/dqdot";
      EXPECT_LT(relativeError(J6, Ja6.rightCols(n)), 1e-9) << where << " da6/dqddot";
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

// d(J6^T W)/dq against AD of CalcPointJacobian6D<AD>^T W, for W fixed in base
// coordinates and for W turning with another body (W = R_other W0).
TEST(Derivatives, PointJacobianTransposeMatchesAutomaticDifferentiation) {
  for (const auto& named : coordinateModels()) {
    const Model& model = named.second;
    const int n = static_cast<int>(model.qdot_size);
    std::mt19937 rng(17);
    const VectorNd q = randomQ(model, rng);
    const unsigned int bodies = static_cast<unsigned int>(model.mBodies.size());
    std::vector<unsigned int> ids;
    for (unsigned int b = 1; b < bodies; ++b)
      ids.push_back(b);
    for (unsigned int f = 0; f < model.mFixedBodies.size(); ++f)
      ids.push_back(model.fixed_body_discriminator + f);
    for (size_t i = 0; i < ids.size(); ++i) {
      const unsigned int body = ids[i], other = ids[(7 * i + 3) % ids.size()];
      const Vector3d point(randomVector(3, rng, 0.5));
      const SpatialVector W0(randomVector(6, rng, 2.));
      for (bool turning : {false, true}) {
        DataTpl<AD> data_ad(model);
        const VectorAD q_ad = seed(q, n, 0);
        MatrixNTpl<AD> J_ad = MatrixNTpl<AD>::Zero(6, n);
        for (Eigen::Index r = 0; r < J_ad.size(); ++r)
          J_ad(r) = AD(0., Eigen::VectorXd::Zero(n));
        CalcPointJacobian6D<AD>(model, data_ad, q_ad, body, constant(point, n), J_ad, true);
        VectorAD W_ad = constant(W0, n);
        if (turning) {
          const Matrix3Tpl<AD> E = CalcBodyWorldOrientation<AD>(model, data_ad, q_ad, other, false);
          W_ad.head(3) = E.transpose() * VectorAD(W_ad.head(3));
          W_ad.tail(3) = E.transpose() * VectorAD(W_ad.tail(3));
        }
        const VectorAD tau_ad = J_ad.transpose() * W_ad;
        const MatrixNd dW = jacobian(W_ad, n);
        SpatialVector W;
        for (int r = 0; r < 6; ++r)
          W[r] = W_ad[r].value();

        Data data(model);
        MatrixNd dtau_dq;
        CalcPointJacobian6DTransposeDerivative(model, data, q, body, point, W,
                                               turning ? &dW : nullptr, dtau_dq);
        EXPECT_LT(relativeError(dtau_dq, jacobian(tau_ad, n)), 1e-9)
            << named.first << " body " << body << (turning ? " turning" : " fixed") << " wrench";
      }
    }
  }
  const Model model = coordinateModels().front().second;
  Data data(model);
  const VectorNd z = VectorNd::Zero(model.qdot_size);
  MatrixNd out, bad = MatrixNd::Zero(3, model.qdot_size);
  SpatialVector W = SpatialVector::Zero();
  EXPECT_ERROR(
      CalcPointJacobian6DTransposeDerivative(model, data, z, 1, Vector3d::Zero(), W, &bad, out),
      Errors::RBDLSizeMismatchError, "dW_dq");
  W[4] = std::nan("");
  EXPECT_ERROR(
      CalcPointJacobian6DTransposeDerivative(model, data, z, 1, Vector3d::Zero(), W, nullptr, out),
      Errors::RBDLInvalidParameterError, "W");
}

namespace {

/// [G^T lambda; G qdd - gamma; G qd; position error] of a set, for the central differences.
VectorNd constraintTerms(const Model& model, ConstraintSet& cs, const VectorNd& q,
                         const VectorNd& qd, const VectorNd& qdd, const VectorNd& lambda) {
  Data data(model);
  const Eigen::Index n = model.qdot_size, m = static_cast<Eigen::Index>(cs.size());
  MatrixNd G = MatrixNd::Zero(m, n);
  CalcConstraintsJacobian(model, data, q, cs, G, true);
  const VectorNd zero = VectorNd::Zero(n);
  UpdateKinematicsCustom<double>(model, data, &q, &qd, &zero);
  VectorNd gamma = VectorNd::Zero(m);
  for (const auto& constraint : cs.constraints)
    constraint->calcGammaData(model, data, 0., q, qd, G, gamma, cs.cache, false);
  VectorNd err = VectorNd::Zero(m);
  CalcConstraintsPositionError(model, data, q, cs, err, true);
  VectorNd out(n + 3 * m);
  out << G.transpose() * lambda, G * qdd - gamma, G * qd, err;
  return out;
}

}  // namespace

// Contacts (two normals on one point, one on a fixed body) and loops (six axes between
// two bodies, two between a body and the base, two from a fixed body) on the random trees:
// CalcConstraintsDerivatives against central differences of G, gamma, G qd and the position errors
// as the set computes them.
TEST(Derivatives, ConstraintTermsMatchCentralDifferences) {
  for (const auto& named : coordinateModels())
    for (LoopAxisConvention convention :
         {LoopAxisConvention::RBDL, LoopAxisConvention::FixedInPredecessor}) {
      Model model = named.second;
      const int n = static_cast<int>(model.qdot_size);
      const unsigned int last = static_cast<unsigned int>(model.mBodies.size()) - 1;
      std::mt19937 rng(19);
      ConstraintSet cs;
      const Vector3d point(randomVector(3, rng, 0.4));
      cs.AddContactConstraint(last, point, Vector3d(1., 0., 0.), "contact x");
      cs.AddContactConstraint(last, point, Vector3d(0., 0.6, 0.8), "contact yz");
      const SpatialTransform Xp = randomTransform(rng), Xs = randomTransform(rng);
      for (int axis = 0; axis < 6; ++axis)
        cs.AddLoopConstraint(2, last, Xp, Xs, SpatialVector(SpatialVector::Unit(axis)), false, 0.1,
                             "loop");
      for (int axis : {1, 3})
        cs.AddLoopConstraint(0, last - 1, randomTransform(rng), Xs,
                             SpatialVector(SpatialVector::Unit(axis)), false, 0.1, "to base");
      if (!model.mFixedBodies.empty()) {  // a fixed body as contact body and as predecessor
        const unsigned int fixed = model.fixed_body_discriminator;
        cs.AddContactConstraint(fixed, Vector3d(randomVector(3, rng, 0.4)), Vector3d(0., 1., 0.),
                                "fixed contact");
        for (int axis : {0, 5})
          cs.AddLoopConstraint(fixed, 3, Xp, Xs, SpatialVector(SpatialVector::Unit(axis)), false,
                               0.1, "from fixed");
      }
      for (const auto& loop : cs.loopConstraints)
        loop->setAxisConvention(convention);
      cs.Bind(model);
      const int m = static_cast<int>(cs.size());
      const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng, 2.),
                     qdd = randomVector(n, rng, 3.), lambda = randomVector(m, rng, 5.);

      MatrixNd numeric_q(n + 3 * m, n), numeric_qd(n + 3 * m, n);
      const double h = 1e-6;
      for (int j = 0; j < n; ++j) {
        VectorNd plus = q, minus = q;
        plus[j] += h, minus[j] -= h;
        numeric_q.col(j) = (constraintTerms(model, cs, plus, qd, qdd, lambda) -
                            constraintTerms(model, cs, minus, qd, qdd, lambda)) /
                           (2. * h);
        plus = qd, minus = qd;
        plus[j] += h, minus[j] -= h;
        numeric_qd.col(j) = (constraintTerms(model, cs, q, plus, qdd, lambda) -
                             constraintTerms(model, cs, q, minus, qdd, lambda)) /
                            (2. * h);
      }
      Data data(model);
      ConstraintDerivatives d;
      CalcConstraintsDerivatives(model, data, q, qd, qdd, lambda, cs, d);
      EXPECT_LT(relativeError(d.dGTlambda_dq, numeric_q.topRows(n)), 1e-7) << named.first;
      EXPECT_LT(relativeError(d.dacc_dq, numeric_q.middleRows(n, m)), 1e-7) << named.first;
      EXPECT_LT(relativeError(d.dacc_dqdot, numeric_qd.middleRows(n, m)), 1e-7) << named.first;
      EXPECT_LT(relativeError(d.dvel_dq, numeric_q.middleRows(n + m, m)), 1e-7) << named.first;
      EXPECT_LT(relativeError(d.derr_dq, numeric_q.bottomRows(m)), 1e-7) << named.first;
    }
}

TEST(Derivatives, ConstraintTermsBadInputNamesTheProblem) {
  Model model = coordinateModels().front().second;
  const VectorNd z = VectorNd::Zero(model.qdot_size);
  Data data(model);
  ConstraintDerivatives d;
  ConstraintSet stabilised;
  stabilised.AddContactConstraint(1, Vector3d::Zero(), Vector3d(0., 0., 1.), "heel");
  stabilised.AddLoopConstraint(1, 2, SpatialTransform(), SpatialTransform(),
                               SpatialVector(SpatialVector::Unit(3)), true, 0.1, "weld");
  stabilised.Bind(model);
  EXPECT_ERROR(CalcConstraintsDerivatives(model, data, z, z, z, VectorNd::Zero(2), stabilised, d),
               Errors::RBDLMissingImplementationError, "weld", "Baumgarte");
  EXPECT_ERROR(CalcConstraintsDerivatives(model, data, z, z, z, VectorNd::Zero(3), stabilised, d),
               Errors::RBDLSizeMismatchError, "lambda");
  ConstraintSet unbound;
  unbound.AddContactConstraint(1, Vector3d::Zero(), Vector3d(0., 0., 1.), "heel");
  EXPECT_ERROR(CalcConstraintsDerivatives(model, data, z, z, z, VectorNd::Zero(1), unbound, d),
               Errors::RBDLInvalidParameterError, "Bind");
}

// The sparse H^-1 and the reuse of NonlinearEffects' kinematics on floating
// bases with spherical joints and external forces: QDDot against ABA,
// dqdd/dtau against a dense inverse of the CRBA's H, a reused Data against a
// fresh one, and QDDot sharing storage with Tau.
TEST(Derivatives, ForwardDynamicsAgreesWithAbaAndDenseInverse) {
  TreeOptions options;
  options.bodies = 8;
  options.floating_base = true;
  options.kinds = {JointKind::Spherical, JointKind::Revolute,  JointKind::Prismatic,
                   JointKind::RevoluteZ, JointKind::Emulated3, JointKind::Fixed};
  for (unsigned int s = 1; s <= 3; ++s) {
    const Model model = randomTree(700 + s, options);
    const int n = static_cast<int>(model.qdot_size);
    std::mt19937 rng(s);
    const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng, 2.),
                   tau = randomVector(n, rng, 5.);
    const std::vector<SpatialVector> f_ext = randomForces(model, rng);
    Data reused(model);
    VectorNd qdd, qdd_aba(n);
    MatrixNd dq, dqd, dtau;
    // First at another state, so that the reused Data holds stale kinematics.
    ForwardDynamicsDerivatives(model, reused, randomQ(model, rng), VectorNd(-qd), tau, qdd, dq, dqd,
                               dtau);
    ForwardDynamicsDerivatives(model, reused, q, qd, tau, qdd, dq, dqd, dtau, &f_ext);
    Data fresh(model);
    ForwardDynamics(model, fresh, q, qd, tau, qdd_aba, &f_ext);
    EXPECT_LT(relativeError(qdd, qdd_aba), 1e-12) << "seed " << s;
    MatrixNd H = MatrixNd::Zero(n, n);
    CompositeRigidBodyAlgorithm(model, fresh, q, H);
    EXPECT_LT(relativeError(dtau, MatrixNd(H.inverse())), 1e-12) << "seed " << s;
    VectorNd qdd_f;
    MatrixNd dq_f, dqd_f, dtau_f;
    ForwardDynamicsDerivatives(model, fresh, q, qd, tau, qdd_f, dq_f, dqd_f, dtau_f, &f_ext);
    EXPECT_LT(relativeError(dq, dq_f), 1e-15) << "seed " << s;
    EXPECT_LT(relativeError(dqd, dqd_f), 1e-15) << "seed " << s;
    VectorNd shared = tau;
    ForwardDynamicsDerivatives(model, fresh, q, qd, shared, shared, dq_f, dqd_f, dtau_f, &f_ext);
    EXPECT_LT(relativeError(shared, qdd), 1e-15) << "seed " << s;
  }
  Model one;
  one.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteY),
              Body(2., Vector3d(0.3, 0., 0.), Vector3d(0.1, 0.2, 0.3)), "pendulum");
  const VectorNd q1 = VectorNd::Constant(1, 0.4), qd1 = VectorNd::Constant(1, -0.7),
                 tau1 = VectorNd::Constant(1, 1.5);
  VectorNd qdd1, qdd1_aba(1);
  MatrixNd dq1, dqd1, dtau1;
  Data data1(one);
  ForwardDynamicsDerivatives(one, data1, q1, qd1, tau1, qdd1, dq1, dqd1, dtau1);
  ForwardDynamics(one, data1, q1, qd1, tau1, qdd1_aba);
  EXPECT_NEAR(qdd1[0], qdd1_aba[0], 1e-12);
  const double inertia = 0.2 + 2. * 0.3 * 0.3;  // I_yy about the joint axis
  EXPECT_NEAR(dtau1(0, 0), 1. / inertia, 1e-12);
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

TEST(Derivatives, WorkArraysAreSizedOnTheFirstDerivativeCall) {
  // A Data of a 10,000-body chain holds none of the derivative work arrays
  // (two of them n x n, 800 MB each here) until a derivative call, and each
  // call sizes only those it uses.
  const unsigned int bodies = 10000;
  Model chain;
  const Body link(1., Vector3d(0., 0., 0.05), Vector3d(0.01, 0.01, 0.001));
  for (unsigned int i = 0; i < bodies; ++i)
    chain.AppendBody(Xtrans(Vector3d(0., 0., 0.1)), Joint(JointTypeRevoluteY), link);
  Data data(chain);
  const Data::DerivativeWork& w = data.derivative_work;
  const auto expect_empty = [&w](const char* when) {
    EXPECT_TRUE(w.v.empty()) << when;
    EXPECT_TRUE(w.Tc.empty()) << when;
    EXPECT_EQ(w.S.size(), 0) << when;
    EXPECT_EQ(w.rhs.size(), 0) << when;
    EXPECT_EQ(w.H.size(), 0) << when;
    EXPECT_EQ(w.dtau_dqdot.size(), 0) << when;
  };
  expect_empty("after Data(model)");
  // A Data of another model is refused before anything is sized.
  const Model other = coordinateModels().front().second;
  const VectorNd other_zero = VectorNd::Zero(other.qdot_size);
  MatrixNd dv, da, da_rate;
  EXPECT_ERROR(CalcPointAccelerationDerivatives(other, data, other_zero, other_zero, other_zero, 1,
                                                Vector3d::Zero(), dv, da, da_rate),
               Errors::RBDLDataMismatchError, "CalcPointAccelerationDerivatives");
  expect_empty("after a refused call");
  // The tip's point derivatives need the per-body and per-DoF arrays only.
  const VectorNd zero = VectorNd::Zero(bodies), ones = VectorNd::Ones(bodies);
  CalcPointAccelerationDerivatives(chain, data, zero, ones, zero, bodies, Vector3d(0., 0., 0.1), dv,
                                   da, da_rate);
  EXPECT_EQ(w.v.size(), chain.mBodies.size());
  EXPECT_EQ(w.S.cols(), static_cast<Eigen::Index>(bodies));
  EXPECT_EQ(w.H.size(), 0);
  EXPECT_EQ(w.dtau_dqdot.size(), 0);
  ASSERT_EQ(dv.cols(), static_cast<Eigen::Index>(bodies));
  EXPECT_TRUE(dv.allFinite() && da.allFinite() && da_rate.allFinite());
  data.resize(chain);
  expect_empty("after resize()");

  // Forward-dynamics derivatives size H and dtau_dqdot on their first call,
  // on a Data and on the Model's own state alike, with the same results.
  Model model = coordinateModels().front().second;
  const int n = static_cast<int>(model.qdot_size);
  std::mt19937 rng(5);
  const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng), tau = randomVector(n, rng);
  Data small(model);
  EXPECT_EQ(small.derivative_work.H.size(), 0);
  VectorNd qdd_data, qdd_model;
  MatrixNd a_q, a_qd, a_tau, b_q, b_qd, b_tau;
  ForwardDynamicsDerivatives(model, small, q, qd, tau, qdd_data, a_q, a_qd, a_tau);
  EXPECT_EQ(small.derivative_work.H.rows(), n);
  EXPECT_EQ(small.derivative_work.dtau_dqdot.cols(), n);
  ForwardDynamicsDerivatives(model, q, qd, tau, qdd_model, b_q, b_qd, b_tau);
  EXPECT_EQ(model.derivative_work.H.rows(), n);
  EXPECT_EQ(qdd_data, qdd_model);
  EXPECT_EQ(a_q, b_q);
  EXPECT_EQ(a_qd, b_qd);
  EXPECT_EQ(a_tau, b_tau);
  // Sized once: a second call gives the same results in the same arrays.
  const double* const h_storage = small.derivative_work.H.data();
  ForwardDynamicsDerivatives(model, small, q, qd, tau, qdd_data, a_q, a_qd, a_tau);
  EXPECT_EQ(small.derivative_work.H.data(), h_storage);
  EXPECT_EQ(a_q, b_q);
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
  // A mass-less leaf behind a revolute joint: H has a zero pivot.
  Model massless;
  massless.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ),
                   Body(1., Vector3d(0.1, 0., 0.), Vector3d(0.1, 0.1, 0.1)), "link");
  massless.AddBody(1, Xtrans(Vector3d(0.2, 0., 0.)), Joint(JointTypeRevoluteY),
                   Body(0., Vector3d::Zero(), Vector3d::Zero()), "ghost");
  const VectorNd z2b = VectorNd::Zero(2);
  EXPECT_ERROR(ForwardDynamicsDerivatives(massless, z2b, z2b, z2b, qdd, dq, dqd, dtau),
               Errors::RBDLInvalidParameterError, "not positive definite", "'ghost'");
}

}  // namespace
