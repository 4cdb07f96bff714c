// RBDL 3.3 source compatibility: names at the scope RBDL declares them and
// the behaviours RBDL programs rely on (see docs/coming-from-rbdl.md).
#include <gtest/gtest.h>
#include <rbdl/rbdl.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace {

// RBDL declares the logging names at global scope; a program without any
// using-directive calls them unqualified.
TEST(RbdlCompatLogging, GlobalNamesAsInRbdl) {
  ClearLogOutput();
  LogOutput << "kept";
  {
    LoggingGuard guard;
    LogOutput << " dropped";
  }
  EXPECT_EQ(LogOutput.str(), "kept");
  LogOutput << " appended";
  EXPECT_EQ(LogOutput.str(), "kept appended");
  ClearLogOutput();
  EXPECT_TRUE(LogOutput.str().empty());
}

TEST(RbdlCompatLogging, QualifiedNamesStillWork) {
  RigidBodyDynamics::ClearLogOutput();
  RigidBodyDynamics::LogOutput << "x";
  EXPECT_EQ(&RigidBodyDynamics::LogOutput, &::LogOutput);
  std::ostringstream target;
  {
    RigidBodyDynamics::LoggingGuard guard(target);
    ::LogOutput << "redirected";
  }
  EXPECT_EQ(target.str(), "redirected");
  EXPECT_EQ(::LogOutput.str(), "x");
  ClearLogOutput();
}

using namespace RigidBodyDynamics::Math;

// RBDL has set(...) on every fixed-size math type; each must assign row by row.
TEST(RbdlCompatMath, SetOnEveryFixedSizeType) {
  Vector3d v3;
  v3.set(1., 2., 3.);
  EXPECT_EQ(v3, Vector3d(1., 2., 3.));
  Vector4d v4;
  v4.set(1., 2., 3., 4.);
  EXPECT_EQ(v4(3), 4.);
  SpatialVector sv;
  sv.set(1., 2., 3., 4., 5., 6.);
  EXPECT_EQ(sv(5), 6.);
  Matrix3d m3;
  m3.set(0., 1., 2., 3., 4., 5., 6., 7., 8.);
  EXPECT_EQ(m3(1, 2), 5.);
  Matrix4d m4;
  m4.set(0., 1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15.);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(m4(r, c), 4. * r + c);
  EXPECT_EQ(m4, Matrix4d(0., 1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15.));
  SpatialMatrix sm;
  sm.set(0., 1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15., 16., 17., 18., 19.,
         20., 21., 22., 23., 24., 25., 26., 27., 28., 29., 30., 31., 32., 33., 34., 35.);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      EXPECT_EQ(sm(r, c), 6. * r + c);
  SpatialMatrix_t sm_t;
  sm_t.set(0., 1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15., 16., 17., 18., 19.,
           20., 21., 22., 23., 24., 25., 26., 27., 28., 29., 30., 31., 32., 33., 34., 35.);
  EXPECT_EQ(sm_t, sm);
}

}  // namespace

namespace {

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

// A floating base carrying a spherical joint: two quaternions in Q.
Model SphericalChain() {
  Model model;
  model.gravity = Vector3d(0., 0., -9.81);
  const Body body(1., Vector3d(0.1, 0.2, 0.3), Vector3d(0.1, 0.2, 0.3));
  const unsigned int base =
      model.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), body, "base");
  model.AddBody(base, Xtrans(Vector3d(0., 0., 1.)), Joint(JointTypeSpherical), body, "ball");
  return model;
}

// RBDL's programs pass Q = Zero(q_size) to models with quaternions; RBDL reads
// (0, 0, 0, 0) as the identity.
TEST(RbdlCompatQuaternion, AllZeroQuaternionIsTheIdentity) {
  Model model = SphericalChain();
  const VectorNd zero = VectorNd::Zero(model.q_size);
  VectorNd identity = zero;
  for (unsigned int i = 1; i < model.mBodies.size(); ++i)
    if (model.mJoints[i].mJointType == JointTypeSpherical)
      model.SetQuaternion(i, Quaternion(0., 0., 0., 1.), identity);
  const VectorNd qdot = VectorNd::LinSpaced(model.qdot_size, 0.1, 0.9);
  const VectorNd tau = VectorNd::LinSpaced(model.qdot_size, -1., 1.);
  VectorNd qddot_zero(model.qdot_size), qddot_identity(model.qdot_size);
  ForwardDynamics(model, zero, qdot, tau, qddot_zero);
  ForwardDynamics(model, identity, qdot, tau, qddot_identity);
  EXPECT_TRUE(qddot_zero.isApprox(qddot_identity, 1e-12));
  const unsigned int ball = model.GetBodyId("ball");
  const Vector3d p(0.3, -0.2, 0.5);
  EXPECT_TRUE(CalcBodyToBaseCoordinates(model, zero, ball, p)
                  .isApprox(CalcBodyToBaseCoordinates(model, identity, ball, p), 1e-12));
}

TEST(RbdlCompatQuaternion, NonUnitAndNaNQuaternionsAreStillRejected) {
  Model model = SphericalChain();
  VectorNd q = VectorNd::Zero(model.q_size);
  VectorNd qddot(model.qdot_size);
  const VectorNd v = VectorNd::Zero(model.qdot_size);
  const unsigned int ball = model.GetBodyId("ball");
  q[model.multdof3_w_index[ball]] = 1e-3;
  EXPECT_THROW(ForwardDynamics(model, q, v, v, qddot), Errors::RBDLInvalidParameterError);
  q[model.multdof3_w_index[ball]] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ForwardDynamics(model, q, v, v, qddot), Errors::RBDLInvalidParameterError);
}

}  // namespace

namespace {

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

// A ZYX Euler joint written as RBDL 3.3's own custom-joint tests write one:
// jcalc keeps X_J in the joint's XJ member and sets model.X_lambda itself
// (RBDL 3.3's Model has no X_J); it never touches model.X_J.
struct Rbdl33EulerZYX : public CustomJoint {
  Rbdl33EulerZYX() {
    mDoFCount = 3;
    S = MatrixNd::Zero(6, 3);
    d_u = MatrixNd::Zero(mDoFCount, 1);
  }
  void setTransformAndS(Model& model, unsigned int joint_id, const VectorNd& q) {
    const unsigned int qi = model.mJoints[joint_id].q_index;
    XJ = Xrotx(q[qi + 2]) * Xroty(q[qi + 1]) * Xrotz(q[qi]);
    const double s1 = std::sin(q[qi + 1]), c1 = std::cos(q[qi + 1]);
    const double s2 = std::sin(q[qi + 2]), c2 = std::cos(q[qi + 2]);
    S.setZero();
    S.block<3, 1>(0, 0) = Vector3d(-s1, c1 * s2, c1 * c2);
    S.block<3, 1>(0, 1) = Vector3d(0., c2, -s2);
    S(0, 2) = 1.;
    model.X_lambda[joint_id] = XJ * model.X_T[joint_id];
  }
  void jcalc(Model& model, unsigned int joint_id, const VectorNd& q,
             const VectorNd& qdot) override {
    setTransformAndS(model, joint_id, q);
    const unsigned int qi = model.mJoints[joint_id].q_index;
    const Vector3d qd = qdot.segment<3>(qi);
    const double s1 = std::sin(q[qi + 1]), c1 = std::cos(q[qi + 1]);
    const double s2 = std::sin(q[qi + 2]), c2 = std::cos(q[qi + 2]);
    // c_J = dS/dt qdot: the time derivatives of the first two columns.
    const Vector3d dcol0(-c1 * qd[1], -s1 * s2 * qd[1] + c1 * c2 * qd[2],
                         -s1 * c2 * qd[1] - c1 * s2 * qd[2]);
    const Vector3d dcol1(0., -s2 * qd[2], -c2 * qd[2]);
    model.v_J[joint_id] = S * qd;
    model.c_J[joint_id].setZero();
    model.c_J[joint_id].head<3>() = dcol0 * qd[0] + dcol1 * qd[1];
  }
  void jcalc_X_lambda_S(Model& model, unsigned int joint_id, const VectorNd& q) override {
    setTransformAndS(model, joint_id, q);
  }
};

// The same chain twice: with the built-in ZYX joint and with the RBDL-style
// custom joint, below a joint frame that is not the identity.
struct CustomJointPair {
  Model reference, custom;
  Rbdl33EulerZYX joint;
  CustomJointPair() {
    const Body body(1.3, Vector3d(0.1, 0.2, 0.3), Vector3d(0.2, 0.3, 0.4));
    const SpatialTransform X_T = Xroty(0.4) * Xtrans(Vector3d(0.3, -0.2, 0.5));
    const unsigned int r1 = reference.AddBody(0, Xtrans(Vector3d(0., 0., 1.)),
                                              Joint(JointTypeRevoluteX), body, "first");
    const unsigned int c1 =
        custom.AddBody(0, Xtrans(Vector3d(0., 0., 1.)), Joint(JointTypeRevoluteX), body, "first");
    const unsigned int r2 = reference.AddBody(r1, X_T, Joint(JointTypeEulerZYX), body, "euler");
    const unsigned int c2 = custom.AddBodyCustomJoint(c1, X_T, &joint, body, "euler");
    reference.AddBody(r2, Xtrans(Vector3d(0., 0.4, 0.)), Joint(JointTypeRevoluteY), body, "last");
    custom.AddBody(c2, Xtrans(Vector3d(0., 0.4, 0.)), Joint(JointTypeRevoluteY), body, "last");
  }
};

TEST(RbdlCompatCustomJoint, Rbdl33StyleJointGetsRbdlKinematics) {
  CustomJointPair pair;
  const VectorNd q = (VectorNd(5) << 0.3, 0.5, -0.7, 1.1, 0.2).finished();
  const VectorNd qdot = (VectorNd(5) << -0.4, 0.9, 0.6, -1.2, 0.8).finished();
  const VectorNd qddot = (VectorNd(5) << 0.5, -0.3, 0.2, 0.7, -0.9).finished();
  UpdateKinematics(pair.reference, q, qdot, qddot);
  UpdateKinematics(pair.custom, q, qdot, qddot);
  for (unsigned int i = 1; i < pair.reference.mBodies.size(); ++i) {
    EXPECT_TRUE(pair.custom.X_base[i].E.isApprox(pair.reference.X_base[i].E, 1e-12)) << i;
    EXPECT_TRUE(pair.custom.X_base[i].r.isApprox(pair.reference.X_base[i].r, 1e-12)) << i;
    EXPECT_TRUE(pair.custom.v[i].isApprox(pair.reference.v[i], 1e-12)) << i;
    EXPECT_TRUE(pair.custom.a[i].isApprox(pair.reference.a[i], 1e-12)) << i;
  }
  const unsigned int last = pair.reference.GetBodyId("last");
  const Vector3d point(0.1, 0.2, -0.3);
  EXPECT_TRUE(CalcBodyToBaseCoordinates(pair.custom, q, last, point)
                  .isApprox(CalcBodyToBaseCoordinates(pair.reference, q, last, point), 1e-12));
  const VectorNd tau = (VectorNd(5) << 1., -2., 0.5, 0.3, -0.1).finished();
  VectorNd qddot_reference(5), qddot_custom(5);
  ForwardDynamics(pair.reference, q, qdot, tau, qddot_reference);
  ForwardDynamics(pair.custom, q, qdot, tau, qddot_custom);
  EXPECT_TRUE(qddot_custom.isApprox(qddot_reference, 1e-10));
}

// A joint writing only part of X_lambda is a programming error reported by name.
struct HalfWrittenJoint : public Rbdl33EulerZYX {
  void jcalc(Model& model, unsigned int joint_id, const VectorNd& q,
             const VectorNd& qdot) override {
    Rbdl33EulerZYX::jcalc(model, joint_id, q, qdot);
    model.X_lambda[joint_id].r(0) = std::numeric_limits<double>::quiet_NaN();
  }
};

TEST(RbdlCompatCustomJoint, PartlyWrittenTransformIsReported) {
  Model model;
  HalfWrittenJoint joint;
  model.AddBodyCustomJoint(0, SpatialTransform(), &joint,
                           Body(1., Vector3d::Zero(), Vector3d::Ones()), "half");
  const VectorNd zero = VectorNd::Zero(3);
  try {
    UpdateKinematics(model, zero, zero, zero);
    FAIL() << "no exception";
  } catch (const Errors::RBDLError& e) {
    EXPECT_NE(std::string(e.what()).find("'half'"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

// RBDL 3.3.1's NonlinearEffects drops c_J of bodies attached to the root,
// which Euler-angle joints have; Sinew's keeps the definition
// NonlinearEffects == InverseDynamics(q, qdot, 0) (docs/coming-from-rbdl.md).
TEST(RbdlCompatDynamics, NonlinearEffectsOfEulerJointsAtTheRoot) {
  for (JointType type :
       {JointTypeEulerZYX, JointTypeEulerXYZ, JointTypeEulerYXZ, JointTypeEulerZXY}) {
    Model model;
    const Body body(1.5, Vector3d(0.1, -0.2, 0.3), Vector3d(0.2, 0.3, 0.4));
    const unsigned int root = model.AddBody(0, SpatialTransform(), Joint(type), body, "root");
    model.AddBody(root, Xtrans(Vector3d(0., 0.5, 0.)), Joint(JointTypeRevoluteX), body, "tip");
    const VectorNd q = (VectorNd(4) << 0.4, -0.6, 0.9, 0.3).finished();
    const VectorNd qdot = (VectorNd(4) << 1.1, -0.7, 0.5, 0.8).finished();
    VectorNd c(4), tau(4);
    NonlinearEffects(model, q, qdot, c);
    InverseDynamics(model, q, qdot, VectorNd::Zero(4), tau);
    EXPECT_TRUE(c.isApprox(tau, 1e-12)) << type;
  }
}

}  // namespace
