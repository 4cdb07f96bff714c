// Every bad-input path raises the matching Errors::RBDL*Error with a
// message that names the argument and the expected and actual values.
#include <rbdl/tpl/Common.h>

#include <functional>
#include <limits>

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

// ---- A Data must belong to the model it is used with (issue 28, item 1).

/// A chain of n revolute bodies, each 1 m below its parent.
Model revoluteChain(unsigned int n) {
  Model model;
  const Body body(1., Vector3d(0., -0.5, 0.), Vector3d(0.1, 0.01, 0.1));
  for (unsigned int i = 0; i < n; ++i)
    model.AppendBody(Xtrans(Vector3d(0., i == 0 ? 0. : -1., 0.)), Joint(JointTypeRevoluteZ), body,
                     "link" + std::to_string(i + 1));
  return model;
}

/// Every Data-form entry point, called with `data` on `model` (a chain of
/// at least two bodies); each must raise RBDLDataMismatchError naming itself.
void expectEveryEntryPointRejects(const Model& model, Data& data, const std::string& detail) {
  const unsigned int n = model.qdot_size;
  const VectorNd q = VectorNd::Constant(n, 0.1), v = VectorNd::Constant(n, 0.2);
  VectorNd out(n);
  MatrixNd H = MatrixNd::Zero(n, n), G3(3, n), G6(6, n), A(n, n), B(n, n), C(n, n);
  const Vector3d p(0.1, 0.2, 0.3);
  const unsigned int body = 2;
  ConstraintSet cs;
  cs.AddContactConstraint(body, p, Vector3d(0., 1., 0.));
  cs.Bind(model);
  ConstraintDerivatives derivatives;
  const VectorNd lambda = VectorNd::Zero(1);
  std::vector<unsigned int> bodies;
  std::vector<SpatialTransform> frames;
  std::vector<SpatialVector> forces;
  MatrixNd Gc(1, n);
  VectorNd err(1);
  ContactConstraint& contact = *cs.contactConstraints[0];
  const std::vector<std::pair<std::string, std::function<void()> > > calls = {
      {"UpdateKinematicsCustom", [&] { UpdateKinematics(model, data, q, v, v); }},
      {"UpdateKinematicsCustom", [&] { UpdateKinematicsCustom<double>(model, data, &q, 0, 0); }},
      {"UpdateKinematicsFromBody",
       [&] { UpdateKinematicsFromBody<double>(model, data, 1, &q, 0, 0); }},
      {"CalcBodyToBaseCoordinates",
       [&] { CalcBodyToBaseCoordinates(model, data, q, body, p, false); }},
      {"CalcBaseToBodyCoordinates",
       [&] { CalcBaseToBodyCoordinates(model, data, q, body, p, false); }},
      {"CalcBodyWorldOrientation", [&] { CalcBodyWorldOrientation(model, data, q, body, false); }},
      {"CalcPointJacobian", [&] { CalcPointJacobian(model, data, q, body, p, G3, false); }},
      {"CalcPointJacobian6D", [&] { CalcPointJacobian6D(model, data, q, body, p, G6, false); }},
      {"CalcBodySpatialJacobian",
       [&] { CalcBodySpatialJacobian(model, data, q, body, G6, false); }},
      {"CalcPointVelocity6D", [&] { CalcPointVelocity(model, data, q, v, body, p, false); }},
      {"CalcPointAcceleration6D",
       [&] { CalcPointAcceleration(model, data, q, v, v, body, p, false); }},
      {"InverseDynamics", [&] { InverseDynamics(model, data, q, v, v, out); }},
      {"NonlinearEffects", [&] { NonlinearEffects(model, data, q, v, out); }},
      {"CompositeRigidBodyAlgorithm", [&] { CompositeRigidBodyAlgorithm(model, data, q, H); }},
      {"ForwardDynamics", [&] { ForwardDynamics(model, data, q, v, v, out); }},
      {"CalcMInvTimesTau", [&] { CalcMInvTimesTau(model, data, q, v, out); }},
      {"ForwardDynamicsLagrangian",
       [&] {
         ForwardDynamicsLagrangian(model, data, q, v, v, out, Math::LinearSolverPartialPivLU,
                                   nullptr, nullptr, nullptr);
       }},
      {"jcalc", [&] { jcalc(model, data, body, q, v); }},
      {"jcalc_X_lambda_S", [&] { jcalc_X_lambda_S(model, data, body, q); }},
      {"InverseDynamicsDerivatives",
       [&] { InverseDynamicsDerivatives(model, data, q, v, v, A, B); }},
      {"ForwardDynamicsDerivatives",
       [&] { ForwardDynamicsDerivatives(model, data, q, v, v, out, A, B, C); }},
      {"CalcPointAccelerationDerivatives",
       [&] { CalcPointAccelerationDerivatives(model, data, q, v, v, body, p, A, B, C); }},
      {"CalcPointAcceleration6DDerivatives",
       [&] { CalcPointAcceleration6DDerivatives(model, data, q, v, v, body, p, A, B, C); }},
      {"CalcPointJacobian6DTransposeDerivative",
       [&] {
         CalcPointJacobian6DTransposeDerivative(model, data, q, body, p, SpatialVector::Ones(),
                                                nullptr, A);
       }},
      {"CalcConstraintsPositionError",
       [&] { CalcConstraintsPositionError(model, data, q, cs, err); }},
      {"CalcConstraintsJacobian", [&] { CalcConstraintsJacobian(model, data, q, cs, Gc); }},
      {"CalcConstraintsVelocityError",
       [&] { CalcConstraintsVelocityError(model, data, q, v, cs, err); }},
      {"CalcConstrainedSystemVariables",
       [&] { CalcConstrainedSystemVariables(model, data, q, v, v, cs); }},
      {"CalcConstrainedSystemVariables",
       [&] { ForwardDynamicsConstraintsDirect(model, data, q, v, v, cs, out); }},
      {"CalcConstrainedSystemVariables",
       [&] { ForwardDynamicsConstraintsRangeSpaceSparse(model, data, q, v, v, cs, out); }},
      {"CalcConstrainedSystemVariables",
       [&] { ForwardDynamicsConstraintsNullSpace(model, data, q, v, v, cs, out); }},
      {"ForwardDynamicsContactsKokkevis",
       [&] { ForwardDynamicsContactsKokkevis(model, data, q, v, v, cs, out); }},
      {"CalcConstraintsDerivatives",
       [&] { CalcConstraintsDerivatives(model, data, q, v, v, lambda, cs, derivatives); }},
      {"ContactConstraint::calcConstraintJacobianData",
       [&] { contact.calcConstraintJacobianData(model, data, 0., q, v, Gc, cs.cache, false); }},
      {"ContactConstraint::calcGammaData",
       [&] { contact.calcGammaData(model, data, 0., q, v, Gc, err, cs.cache, false); }},
      {"ContactConstraint::calcPositionErrorData",
       [&] { contact.calcPositionErrorData(model, data, 0., q, err, cs.cache, false); }},
      {"ContactConstraint::calcVelocityErrorData",
       [&] { contact.calcVelocityErrorData(model, data, 0., q, v, Gc, err, cs.cache, false); }},
      {"ContactConstraint::calcConstraintForcesData",
       [&] {
         contact.calcConstraintForcesData(model, data, 0., q, v, Gc, lambda, bodies, frames, forces,
                                          cs.cache, false, false);
       }},
  };
  for (const auto& call : calls)
    EXPECT_ERROR(call.second(), Errors::RBDLDataMismatchError, call.first + ": expected a Data",
                 detail);
}

TEST(DataOfAnotherModel, DataOfASmallerModelIsRejectedEverywhere) {
  const Model chain3 = revoluteChain(3), chain10 = revoluteChain(10);
  Data data(chain3);
  expectEveryEntryPointRejects(chain10, data, "a Data sized for 4 bodies");
}

TEST(DataOfAnotherModel, DataOfALargerModelIsRejectedEverywhere) {
  const Model chain3 = revoluteChain(3), chain10 = revoluteChain(10);
  Data data(chain10);
  expectEveryEntryPointRejects(chain3, data, "a Data sized for 11 bodies");
}

TEST(DataOfAnotherModel, DefaultConstructedDataIsRejectedEverywhere) {
  const Model chain = revoluteChain(3);
  Data data;
  expectEveryEntryPointRejects(chain, data, "never sized (default-constructed)");
}

TEST(DataOfAnotherModel, DataMadeBeforeAddBodyIsRejectedEverywhere) {
  Model chain = revoluteChain(3);
  Data data(chain);
  chain.AppendBody(Xtrans(Vector3d(0., -1., 0.)), Joint(JointTypeRevoluteZ),
                   Body(1., Vector3d(0., -0.5, 0.), Vector3d(0.1, 0.01, 0.1)), "link4");
  expectEveryEntryPointRejects(chain, data, "a Data sized for 4 bodies");
  // A fixed body changes no size, but the model changed: the Data is refused too.
  Data grown(chain);
  chain.AddBody(4, Xtrans(Vector3d(0., -1., 0.)), Joint(JointTypeFixed), Body(), "tip");
  expectEveryEntryPointRejects(chain, grown, "for this model before it changed");
  grown.resize(chain);
  VectorNd q = VectorNd::Zero(4), out(4);
  EXPECT_NO_THROW(ForwardDynamics(chain, grown, q, q, q, out));
}

TEST(DataOfAnotherModel, DataOfAStructurallyEqualModelBuiltSeparatelyIsRejected) {
  const Model first = revoluteChain(3), second = revoluteChain(3);
  Data data(first);
  expectEveryEntryPointRejects(second, data, "for another model");
}

TEST(DataOfAnotherModel, DataServesACopyOfItsModel) {
  const Model original = revoluteChain(3);
  Data data(original);
  const Model copy = original;
  const VectorNd q = VectorNd::Constant(3, 0.3);
  VectorNd from_original(3), from_copy(3);
  ForwardDynamics(original, data, q, q, q, from_original);
  ForwardDynamics(copy, data, q, q, q, from_copy);
  EXPECT_EQ(from_original, from_copy);
}

TEST(DataOfAnotherModel, ModelsOwnStateFollowsAddBody) {
  // RBDL-style calls on the Model keep working while the model grows. AddBody
  // leaves the Model's own per-body state to the first call, which sizes it
  // (S of the new joint included), so that building stays cheap.
  Model model;
  for (unsigned int n = 1; n <= 4; ++n) {
    const unsigned int id =
        model.AppendBody(Xtrans(Vector3d(0., n == 1 ? 0. : -1., 0.)), Joint(JointTypeRevoluteZ),
                         Body(1., Vector3d(0., -0.5, 0.), Vector3d(1, 1, 1)));
    EXPECT_FALSE(model.members_sized);
    const VectorNd q = VectorNd::Constant(n, 0.1);
    VectorNd qdd(n);
    ForwardDynamics(model, q, q, q, qdd);
    EXPECT_TRUE(qdd.allFinite());
    EXPECT_TRUE(model.members_sized);
    ASSERT_EQ(model.X_base.size(), model.mBodies.size());
    EXPECT_EQ(model.S[id], SpatialVector(0., 0., 1., 0., 0., 0.));
    Data data(model);
    VectorNd qdd_data(n);
    ForwardDynamics(model, data, q, q, q, qdd_data);
    EXPECT_EQ(qdd, qdd_data);
  }
  // A copy of the Model's own state taken right after AddBody, before any
  // call sized it, is a Data of the model: it is sized on first use.
  model.AppendBody(Xtrans(Vector3d(0., -1., 0.)), Joint(JointTypeRevoluteZ),
                   Body(1., Vector3d(0., -0.5, 0.), Vector3d(1, 1, 1)));
  const Model& shared = model;
  Data copy = shared.internalData();
  const VectorNd q = VectorNd::Constant(5, 0.1);
  VectorNd qdd_copy(5), qdd(5);
  ForwardDynamics(shared, copy, q, q, q, qdd_copy);
  ForwardDynamics(model, q, q, q, qdd);
  EXPECT_EQ(qdd, qdd_copy);
}

TEST(DataOfAnotherModel, InertiaChangesBeforeTheModelsStateIsSized) {
  // Inertial parameters set, and fixed bodies added, while the Model's own
  // state waits for its first use (and after it) reach the dynamics.
  Model model = revoluteChain(3);
  ASSERT_FALSE(model.members_sized);
  model.SetBodyMass(3, 2.);
  const VectorNd q = VectorNd::Constant(3, 0.2);
  VectorNd qdd(3), qdd_reference(3);
  ForwardDynamics(model, q, q, q, qdd);
  Model reference = revoluteChain(2);
  reference.AppendBody(Xtrans(Vector3d(0., -1., 0.)), Joint(JointTypeRevoluteZ),
                       Body(2., Vector3d(0., -0.5, 0.), Vector3d(0.1, 0.01, 0.1)), "link3");
  Data reference_data(reference);
  ForwardDynamics(reference, reference_data, q, q, q, qdd_reference);
  EXPECT_EQ(qdd, qdd_reference);
  ASSERT_TRUE(model.members_sized);
  const Body load(0.5, Vector3d(0., -0.2, 0.), Vector3d(0.01, 0.01, 0.01));
  model.AddBody(3, Xtrans(Vector3d(0., -1., 0.)), Joint(JointTypeFixed), load, "load");
  reference.AddBody(3, Xtrans(Vector3d(0., -1., 0.)), Joint(JointTypeFixed), load, "load");
  ForwardDynamics(model, q, q, q, qdd);
  Data fresh(reference);
  ForwardDynamics(reference, fresh, q, q, q, qdd_reference);
  EXPECT_EQ(qdd, qdd_reference);
}

// ---- Non-finite arguments and overflowing results (issue 28, item 7).

TEST(NonFinite, PointsGravityAndOverflowAreRefused) {
  Model model = revoluteChain(3);
  const VectorNd q = VectorNd::Constant(3, 0.1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  MatrixNd G3 = MatrixNd::Zero(3, 3), G6 = MatrixNd::Zero(6, 3);
  const Vector3d nan_point(0., nan, 0.), inf_point(inf, 0., 0.);
  // A NaN point gave an all-NaN Jacobian, an infinite one an infinite position.
  EXPECT_ERROR(CalcPointJacobian(model, q, 2, nan_point, G3), Errors::RBDLInvalidParameterError,
               "CalcPointJacobian", "point_position[1] is nan");
  EXPECT_ERROR(CalcPointJacobian6D(model, q, 2, nan_point, G6), Errors::RBDLInvalidParameterError,
               "CalcPointJacobian6D", "point_position[1]");
  EXPECT_ERROR(CalcBodyToBaseCoordinates(model, q, 2, inf_point), Errors::RBDLInvalidParameterError,
               "CalcBodyToBaseCoordinates", "body_point_position[0] is inf");
  EXPECT_ERROR(CalcBaseToBodyCoordinates(model, q, 2, inf_point), Errors::RBDLInvalidParameterError,
               "CalcBaseToBodyCoordinates", "base_point_position[0]");
  EXPECT_ERROR(CalcPointVelocity(model, q, q, 2, nan_point), Errors::RBDLInvalidParameterError,
               "CalcPointVelocity6D", "point_position");
  EXPECT_ERROR(CalcPointAcceleration(model, q, q, q, 2, nan_point),
               Errors::RBDLInvalidParameterError, "CalcPointAcceleration6D", "point_position");
  Data data(model);
  MatrixNd A, B, C;
  EXPECT_ERROR(CalcPointAccelerationDerivatives(model, data, q, q, q, 2, nan_point, A, B, C),
               Errors::RBDLInvalidParameterError, "CalcPointAccelerationDerivatives",
               "point_position");
  EXPECT_ERROR(CalcPointJacobian6DTransposeDerivative(model, data, q, 2, inf_point,
                                                      SpatialVector::Ones(), nullptr, A),
               Errors::RBDLInvalidParameterError, "point_position");
  // NaN gravity gave NaN torques and accelerations.
  VectorNd out(3);
  model.gravity = Vector3d(0., nan, 0.);
  EXPECT_ERROR(ForwardDynamics(model, q, q, q, out), Errors::RBDLInvalidParameterError,
               "ForwardDynamics", "model.gravity[1] is nan");
  EXPECT_ERROR(InverseDynamics(model, q, q, q, out), Errors::RBDLInvalidParameterError,
               "InverseDynamics", "model.gravity");
  EXPECT_ERROR(NonlinearEffects(model, q, q, out), Errors::RBDLInvalidParameterError,
               "NonlinearEffects", "model.gravity");
  EXPECT_ERROR(InverseDynamicsDerivatives(model, data, q, q, q, A, B),
               Errors::RBDLInvalidParameterError, "InverseDynamicsDerivatives", "model.gravity");
  model.gravity = Vector3d(0., -9.81, 0.);
  // QDot = 1e200 is finite, but v x I v overflows: NaN came out.
  const VectorNd huge = VectorNd::Constant(3, 1e200);
  EXPECT_ERROR(ForwardDynamics(model, q, huge, q, out), Errors::RBDLInvalidParameterError,
               "ForwardDynamics", "the result QDDot[", "overflows");
  EXPECT_ERROR(InverseDynamics(model, q, huge, q, out), Errors::RBDLInvalidParameterError,
               "InverseDynamics", "the result Tau[");
  EXPECT_ERROR(NonlinearEffects(model, q, huge, out), Errors::RBDLInvalidParameterError,
               "NonlinearEffects", "the result Tau[");
  EXPECT_ERROR(CalcMInvTimesTau(model, q, VectorNd::Constant(3, 1e308), out),
               Errors::RBDLInvalidParameterError, "CalcMInvTimesTau", "the result QDDot[");
  // Ordinary values still pass.
  EXPECT_NO_THROW(ForwardDynamics(model, q, q, q, out));
  EXPECT_TRUE(out.allFinite());
}

}  // namespace
