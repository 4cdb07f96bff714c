// Every bad-input path raises the matching Errors::RBDL*Error with a
// message that names the argument and the expected and actual values.
#include <rbdl/tpl/Common.h>

#include "test_helpers.h"

using namespace sinew_test;

namespace {

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    TreeOptions options;
    options.floating_base = true;
    options.bodies = 4;
    options.kinds = {JointKind::RevoluteX, JointKind::Spherical, JointKind::Fixed};
    model_ = randomTree(5, options);
    std::mt19937 rng(1);
    q_ = randomQ(model_, rng);
    v_ = randomVector(model_.qdot_size, rng);
    n_ = model_.qdot_size;
  }
  Model model_;
  VectorNd q_, v_;
  unsigned int n_;
};

TEST_F(BadInput, WrongVectorSizesNameArgumentAndSizes) {
  VectorNd out(n_), short_v(n_ - 1);
  const std::string expected = "expected " + std::to_string(n_);
  const std::string got = "size " + std::to_string(n_ - 1);
  EXPECT_ERROR(ForwardDynamics(model_, q_, short_v, v_, out), Errors::RBDLSizeMismatchError,
               "ForwardDynamics", "QDot", got, expected);
  EXPECT_ERROR(ForwardDynamics(model_, q_, v_, short_v, out), Errors::RBDLSizeMismatchError, "Tau");
  EXPECT_ERROR(ForwardDynamics(model_, q_, v_, v_, short_v), Errors::RBDLSizeMismatchError,
               "QDDot");
  EXPECT_ERROR(ForwardDynamics(model_, VectorNd(q_.head(n_)), v_, v_, out),
               Errors::RBDLSizeMismatchError, "Q", "model.q_size");
  EXPECT_ERROR(InverseDynamics(model_, q_, v_, short_v, out), Errors::RBDLSizeMismatchError,
               "InverseDynamics", "QDDot");
  EXPECT_ERROR(InverseDynamics(model_, q_, v_, v_, short_v), Errors::RBDLSizeMismatchError, "Tau");
  EXPECT_ERROR(NonlinearEffects(model_, q_, short_v, out), Errors::RBDLSizeMismatchError,
               "NonlinearEffects", "QDot");
  EXPECT_ERROR(CalcMInvTimesTau(model_, q_, short_v, out), Errors::RBDLSizeMismatchError,
               "CalcMInvTimesTau", "Tau");
  MatrixNd H(n_, n_ - 1);
  EXPECT_ERROR(CompositeRigidBodyAlgorithm(model_, q_, H), Errors::RBDLSizeMismatchError,
               "CompositeRigidBodyAlgorithm", "H",
               std::to_string(n_) + " x " + std::to_string(n_ - 1));
  MatrixNd G(3, n_ + 1);
  EXPECT_ERROR(CalcPointJacobian(model_, q_, 1, Vector3d::Zero(), G), Errors::RBDLSizeMismatchError,
               "CalcPointJacobian", "G");
  MatrixNd G6(3, n_);
  EXPECT_ERROR(CalcPointJacobian6D(model_, q_, 1, Vector3d::Zero(), G6),
               Errors::RBDLSizeMismatchError, "CalcPointJacobian6D");
  EXPECT_ERROR(CalcBodySpatialJacobian(model_, q_, 1, G6), Errors::RBDLSizeMismatchError,
               "CalcBodySpatialJacobian");
  std::vector<SpatialVector> f_ext(model_.mBodies.size() - 1, SpatialVector::Zero());
  EXPECT_ERROR(ForwardDynamics(model_, q_, v_, v_, out, &f_ext), Errors::RBDLSizeMismatchError,
               "f_ext", "model.mBodies.size()");
  EXPECT_ERROR(UpdateKinematics(model_, q_, short_v, v_), Errors::RBDLSizeMismatchError,
               "UpdateKinematicsCustom", "QDot");
  EXPECT_ERROR(model_.GetQuaternion(model_.GetBodyId("floating_base"), short_v),
               Errors::RBDLSizeMismatchError, "GetQuaternion");
}

TEST(StateCheck, EveryNonFiniteEntryIsFoundAndExtremeFiniteValuesPass) {
  // The check ORs the exponent fields of all entries in one (vectorized)
  // loop: every position, including the tail of odd sizes, must be found.
  const double inf = std::numeric_limits<double>::infinity();
  const double finite_extremes[] = {std::numeric_limits<double>::max(),
                                    -std::numeric_limits<double>::max(),
                                    std::numeric_limits<double>::denorm_min(),
                                    -0.,
                                    1e-308,
                                    1.};
  for (long n = 1; n <= 9; ++n) {
    VectorNd v(n);
    for (long k = 0; k < n; ++k)
      v[k] = finite_extremes[k % 6];
    EXPECT_NO_THROW(Internal::checkState("check", "v", v, n, "n")) << "size " << n;
    for (long k = 0; k < n; ++k)
      for (double bad : {inf, -inf, std::numeric_limits<double>::quiet_NaN()}) {
        VectorNd w = v;
        w[k] = bad;
        const std::string index = "v[" + std::to_string(k) + "]";
        EXPECT_ERROR(Internal::checkState("check", "v", w, n, "n"),
                     Errors::RBDLInvalidParameterError, index.c_str());
      }
  }
}

TEST_F(BadInput, NonFiniteStateIsRejected) {
  VectorNd out(n_);
  VectorNd bad_q = q_;
  bad_q[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_ERROR(ForwardDynamics(model_, bad_q, v_, v_, out), Errors::RBDLInvalidParameterError,
               "ForwardDynamics", "Q[1]", "nan");
  VectorNd bad_v = v_;
  bad_v[2] = std::numeric_limits<double>::infinity();
  EXPECT_ERROR(ForwardDynamics(model_, q_, v_, bad_v, out), Errors::RBDLInvalidParameterError,
               "Tau[2]", "inf");
  EXPECT_ERROR(InverseDynamics(model_, q_, bad_v, v_, out), Errors::RBDLInvalidParameterError,
               "QDot[2]");
  EXPECT_ERROR(CalcPointVelocity(model_, q_, bad_v, 1, Vector3d::Zero()),
               Errors::RBDLInvalidParameterError, "QDot[2]");
  std::vector<SpatialVector> f_ext(model_.mBodies.size(), SpatialVector::Zero());
  f_ext[1][4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_ERROR(InverseDynamics(model_, q_, v_, v_, out, &f_ext), Errors::RBDLInvalidParameterError,
               "f_ext[10]");
}

TEST_F(BadInput, UnnormalisedQuaternionIsRejected) {
  VectorNd out(n_);
  VectorNd bad_q = q_;
  const unsigned int base = model_.GetBodyId("floating_base");
  bad_q[model_.multdof3_w_index[base]] *= 1.1;
  EXPECT_ERROR(ForwardDynamics(model_, bad_q, v_, v_, out), Errors::RBDLInvalidParameterError,
               "quaternion", "floating_base", "norm");
  EXPECT_ERROR(CalcBodyToBaseCoordinates(model_, bad_q, base, Vector3d::Zero()),
               Errors::RBDLInvalidParameterError, "quaternion");
}

TEST_F(BadInput, UnknownBodyIdsAreRejected) {
  const unsigned int unknown = model_.GetBodyId("no such body");
  EXPECT_ERROR(CalcBodyToBaseCoordinates(model_, q_, unknown, Vector3d::Zero()),
               Errors::RBDLInvalidParameterError, "CalcBodyToBaseCoordinates",
               std::to_string(unknown), "GetBodyId");
  const unsigned int past_end = static_cast<unsigned int>(model_.mBodies.size());
  MatrixNd G = MatrixNd::Zero(3, n_);
  EXPECT_ERROR(CalcPointJacobian(model_, q_, past_end, Vector3d::Zero(), G),
               Errors::RBDLInvalidParameterError, std::to_string(past_end));
  EXPECT_ERROR(CalcPointAcceleration(model_, q_, v_, v_, past_end, Vector3d::Zero()),
               Errors::RBDLInvalidParameterError, "CalcPointAcceleration6D");
  EXPECT_ERROR(CalcBodyWorldOrientation(model_, q_, model_.fixed_body_discriminator + 99),
               Errors::RBDLInvalidParameterError, "CalcBodyWorldOrientation");
  EXPECT_ERROR(model_.GetParentBodyId(past_end), Errors::RBDLInvalidParameterError,
               "GetParentBodyId");
  EXPECT_ERROR(model_.AddBody(past_end, SpatialTransform(), Joint(JointTypeRevoluteX), Body(), "x"),
               Errors::RBDLInvalidParameterError, "parent id", std::to_string(past_end));
  EXPECT_ERROR(model_.SetBodyMass(past_end, 1.0), Errors::RBDLInvalidParameterError, "SetBodyMass");
}

TEST(BadModel, ZeroMassMovingBodyIsNamed) {
  Model model;
  const unsigned int a = model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ),
                                       Body(1., Vector3d(1., 0., 0.), Vector3d(1., 1., 1.)), "arm");
  model.AddBody(a, Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeRevoluteZ), Body(), "ghost");
  VectorNd q = VectorNd::Zero(2), out(2);
  EXPECT_ERROR(ForwardDynamics(model, q, q, q, out), Errors::RBDLInvalidParameterError,
               "ForwardDynamics", "ghost", "without mass");
  EXPECT_ERROR(CalcMInvTimesTau(model, q, q, out), Errors::RBDLInvalidParameterError, "ghost");
  // A mass-less body with massive descendants is fine (virtual bodies are such).
  model.AddBody(model.GetBodyId("ghost"), Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeRevoluteX),
                Body(1., Vector3d(0., 1., 0.), Vector3d(1., 1., 1.)), "hand");
  VectorNd q3 = VectorNd::Zero(3), out3(3);
  EXPECT_NO_THROW(ForwardDynamics(model, q3, q3, q3, out3));
}

TEST(BadModel, InvalidBodiesJointsAndNames) {
  Model model;
  const SpatialTransform X;
  EXPECT_ERROR(model.AddBody(0, X, Joint(JointTypeRevoluteZ),
                             Body(-1., Vector3d::Zero(), Vector3d::Ones()), "neg"),
               Errors::RBDLInvalidParameterError, "'neg'", "mass", "-1");
  EXPECT_ERROR(
      model.AddBody(0, X, Joint(JointTypeRevoluteZ),
                    Body(1., Vector3d::Zero(), Matrix3d(1., 0.5, 0., 0., 1., 0., 0., 0., 1.)),
                    "asym"),
      Errors::RBDLInvalidParameterError, "'asym'", "symmetric");
  EXPECT_ERROR(model.AddBody(0, X, Joint(JointTypeRevoluteZ),
                             Body(1., Vector3d::Zero(), Vector3d(-1., 1., 1.)), "negI"),
               Errors::RBDLInvalidParameterError, "negative principal moment");
  EXPECT_ERROR(model.AddBody(0, X, Joint(JointTypeRevoluteZ),
                             Body(1., Vector3d(std::nan(""), 0., 0.), Vector3d::Ones()), "nancom"),
               Errors::RBDLInvalidParameterError, "centre of mass");
  EXPECT_ERROR(model.AddBody(0, X, Joint(), Body(1., Vector3d::Zero(), Vector3d::Ones()), "undef"),
               Errors::RBDLInvalidParameterError, "JointTypeUndefined");
  EXPECT_ERROR(model.AddBody(0, SpatialTransform(Matrix3d::Ones(), Vector3d::Zero()),
                             Joint(JointTypeRevoluteZ),
                             Body(1., Vector3d::Zero(), Vector3d::Ones()), "skew"),
               Errors::RBDLInvalidParameterError, "orthonormal");
  model.AddBody(0, X, Joint(JointTypeRevoluteZ), Body(1., Vector3d::Zero(), Vector3d::Ones()),
                "dup");
  EXPECT_ERROR(model.AddBody(0, X, Joint(JointTypeRevoluteZ),
                             Body(1., Vector3d::Zero(), Vector3d::Ones()), "dup"),
               Errors::RBDLInvalidParameterError, "'dup'", "already exists");
  EXPECT_ERROR((void)Joint(JointTypeRevolute, Vector3d(1., 1., 0.)),
               Errors::RBDLInvalidParameterError, "unit vector");
  EXPECT_ERROR((void)Joint(JointTypeRevolute), Errors::RBDLInvalidParameterError, "Revolute");
  EXPECT_ERROR((void)Joint(JointTypeCustom, 0), Errors::RBDLInvalidParameterError,
               "dof must be 1 to 6");
  EXPECT_ERROR((void)Joint(SpatialVector::Zero()), Errors::RBDLInvalidParameterError, "is zero");
  EXPECT_ERROR(model.AddBodyCustomJoint(0, X, nullptr, Body(), "c"),
               Errors::RBDLInvalidParameterError, "NULL");
  EXPECT_ERROR(model.SetBodyMass(1, -2.), Errors::RBDLInvalidParameterError, "mass");
}

TEST(BadModel, KinematicsLevelsNeedTheirPredecessors) {
  Model model;
  model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ),
                Body(1., Vector3d::Ones(), Vector3d::Ones()));
  const VectorNd v = VectorNd::Zero(1);
  EXPECT_ERROR(UpdateKinematicsCustom(model, NULL, &v, NULL), Errors::RBDLInvalidParameterError,
               "QDot given without Q");
  const VectorNd q0 = VectorNd::Zero(1);
  EXPECT_ERROR(UpdateKinematicsFromBody(model, 0, &q0, NULL, NULL),
               Errors::RBDLInvalidParameterError, "expected first_body in [1, 1]");
  EXPECT_ERROR(UpdateKinematicsFromBody(model, 2, &q0, NULL, NULL),
               Errors::RBDLInvalidParameterError, "(a movable body id), got 2");
  EXPECT_ERROR(UpdateKinematicsFromBody(model, 1, NULL, &v, NULL),
               Errors::RBDLInvalidParameterError, "UpdateKinematicsFromBody: QDot given without Q");
  const VectorNd q_wrong = VectorNd::Zero(3);
  EXPECT_ERROR(UpdateKinematicsFromBody(model, 1, &q_wrong, NULL, NULL),
               Errors::RBDLSizeMismatchError, "UpdateKinematicsFromBody");
  EXPECT_ERROR(Utils::CalcZeroMomentPoint(model, v, v, v, NULL), Errors::RBDLInvalidParameterError,
               "zmp");
  double mass;
  Vector3d com, acc;
  EXPECT_ERROR(Utils::CalcCenterOfMass(model, v, v, NULL, mass, com, NULL, &acc),
               Errors::RBDLInvalidParameterError, "qddot");
  MatrixNd L(2, 2);
  EXPECT_ERROR(SparseFactorizeLTL(model, L), Errors::RBDLSizeMismatchError, "SparseFactorizeLTL");
  EXPECT_ERROR(SparseMultiplyHx(model, L), Errors::RBDLMissingImplementationError,
               "SparseMultiplyHx");
}

}  // namespace
