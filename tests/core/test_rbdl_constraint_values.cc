// Loop-constraint and contact values of RBDL 3.3.1's own test programs
// (LoopConstraintsTests with its PendulumModels, ContactsTests), transcribed as
// numbers on models built as RBDL builds them. They depend on RBDL's conventions:
// the loop axes carried into base coordinates with the frame origin mixed into
// rotational axes, gamma's velocity-product term and the frames of calcForces.
#include <cmath>

#include "test_helpers.h"

using namespace sinew_test;

namespace {

const double kPrec = 1e-11;

/// RBDL's perpendicular double pendulum on joint coordinates: link 1 turns about the
/// base z axis, link 2 about link 1's y axis at link 1's end (0, -l1, 0).
struct PendulumJointCoordinates {
  Model model;
  unsigned int idB1 = 0, idB2 = 0;
  const double l1 = 1., l2 = 1., m1 = 1., m2 = 1.;
  PendulumJointCoordinates() {
    model.gravity = Vector3d(0., -9.81, 0.);
    idB1 = model.AddBody(0, Xtrans(Vector3d::Zero()), Joint(SpatialVector(0., 0., 1., 0., 0., 0.)),
                         link1(), "body1");
    idB2 = model.AddBody(idB1, Xtrans(Vector3d(0., -l1, 0.)),
                         Joint(SpatialVector(0., 1., 0., 0., 0., 0.)), link2(), "body2");
  }
  Body link1() const {
    return Body(
        m1, Vector3d(0., -0.5 * l1, 0.),
        Matrix3d(m1 * l1 * l1 / 3., 0., 0., 0., m1 * l1 * l1 / 30., 0., 0., 0., m1 * l1 * l1 / 3.));
  }
  Body link2() const {
    return Body(
        m2, Vector3d(0.5 * l2, 0., 0.),
        Matrix3d(m2 * l2 * l2 / 30., 0., 0., 0., m2 * l2 * l2 / 3., 0., 0., 0., m2 * l2 * l2 / 3.));
  }
};

/// The same pendulum in absolute coordinates: both links on 6-dof joints (x, y, z
/// translations, then z, y, x rotations) from the base, link 1 pinned to the ground by
/// five loop rows (group "RzLink1"), link 2 to link 1's end by five rows that leave the
/// rotation about link 1's y axis free (group "RyLink1").
struct PendulumAbsoluteCoordinates {
  PendulumJointCoordinates joint;
  Model model;
  ConstraintSet cs;
  unsigned int idB1 = 0, idB2 = 0;
  const SpatialTransform X_p1 = Xtrans(Vector3d::Zero()), X_s1 = Xtrans(Vector3d::Zero());
  const SpatialTransform X_p2 = Xtrans(Vector3d(0., -1., 0.)), X_s2 = Xtrans(Vector3d::Zero());
  PendulumAbsoluteCoordinates() {
    model.gravity = Vector3d(0., -9.81, 0.);
    const Joint free(SpatialVector(0., 0., 0., 1., 0., 0.), SpatialVector(0., 0., 0., 0., 1., 0.),
                     SpatialVector(0., 0., 0., 0., 0., 1.), SpatialVector(0., 0., 1., 0., 0., 0.),
                     SpatialVector(0., 1., 0., 0., 0., 0.), SpatialVector(1., 0., 0., 0., 0., 0.));
    idB1 = model.AddBody(0, Xtrans(Vector3d::Zero()), free, joint.link1());
    idB2 = model.AddBody(0, Xtrans(Vector3d::Zero()), free, joint.link2());
    const SpatialVector axes1[5] = {
        SpatialVector(0, 0, 0, 1, 0, 0), SpatialVector(0, 0, 0, 0, 1, 0),
        SpatialVector(0, 0, 0, 0, 0, 1), SpatialVector(1, 0, 0, 0, 0, 0),
        SpatialVector(0, 1, 0, 0, 0, 0)};
    const SpatialVector axes2[5] = {
        SpatialVector(0, 0, 0, 1, 0, 0), SpatialVector(0, 0, 0, 0, 1, 0),
        SpatialVector(0, 0, 0, 0, 0, 1), SpatialVector(1, 0, 0, 0, 0, 0),
        SpatialVector(0, 0, 1, 0, 0, 0)};
    for (const SpatialVector& axis : axes1)
      cs.AddLoopConstraint(0, idB1, X_p1, X_s1, axis, false, 0.1, "RzLink1");
    for (const SpatialVector& axis : axes2)
      cs.AddLoopConstraint(idB1, idB2, X_p2, X_s2, axis, false, 0.1, "RyLink1");
    cs.Bind(model);
  }
};

/// The absolute-coordinate state equivalent to the joint angles (pi/3, pi/6).
struct PendulumState {
  PendulumAbsoluteCoordinates dba;
  VectorNd q_joint = Vector2d(M_PI / 3., M_PI / 6.);
  VectorNd q = VectorNd::Zero(12), tau = VectorNd::Zero(12);
  Vector3d r010, r020;
  PendulumState() {
    PendulumJointCoordinates& dbj = dba.joint;
    VectorNd tau_joint(2);
    InverseDynamics(dbj.model, q_joint, VectorNd::Zero(2), VectorNd::Zero(2), tau_joint);
    r010 = CalcBodyToBaseCoordinates(dbj.model, q_joint, dbj.idB1, Vector3d::Zero(), true);
    r020 = CalcBodyToBaseCoordinates(dbj.model, q_joint, dbj.idB2, Vector3d::Zero(), true);
    q.segment<3>(0) = r010;
    q[3] = q_joint[0];
    q.segment<3>(6) = r020;
    q[9] = q_joint[0];
    q[10] = q_joint[1];
    tau[3] = tau_joint[0];
    tau[10] = tau_joint[1];
  }
};

}  // namespace

// RBDL's TestExtendedConstraintFunctionsLoop: position and velocity errors of a 1 m
// shift and a 2 m/s velocity of link 1 along x. The last velocity error (rotation about
// z of link 1's end frame) is 2 l1 cos(pi/3) = 1 because RBDL mixes the frame origin
// into rotational axes; without the mixing it is 0.
TEST(RbdlLoopValues, PendulumErrorsAndVelocityErrors) {
  PendulumState s;
  ConstraintSet& cs = s.dba.cs;
  const double c = std::cos(M_PI / 3.), sn = std::sin(M_PI / 3.);
  VectorNd q_err = s.q, qd_err = VectorNd::Zero(12);
  q_err[0] += 1.;
  qd_err[0] += 2.;
  VectorNd err(cs.size()), errd(cs.size());
  CalcConstraintsPositionError(s.dba.model, q_err, cs, err, true);
  CalcConstraintsVelocityError(s.dba.model, s.q, qd_err, cs, errd, true);
  VectorNd err_expected = VectorNd::Zero(10), errd_expected = VectorNd::Zero(10);
  err_expected[0] = 1.;
  err_expected[5] = -c;
  err_expected[6] = sn;
  errd_expected[0] = 2.;
  errd_expected[5] = -2. * c;
  errd_expected[6] = 2. * sn;
  errd_expected[9] = 2. * s.dba.joint.l1 * c;
  EXPECT_NEAR(errd_expected[9], 1., 1e-15);
  EXPECT_TRUE(Near(err_expected, err, kPrec));
  EXPECT_TRUE(Near(errd_expected, errd, kPrec));

  // The same per group, and the Baumgarte terms RBDL derives from them.
  const unsigned int ry = cs.getGroupIndexByName("RyLink1");
  ASSERT_EQ(ry, 1u);
  VectorNd err1, errd1, bg;
  cs.calcPositionError(ry, s.dba.model, q_err, err1, true);
  cs.calcVelocityError(ry, s.dba.model, s.q, qd_err, errd1, true);
  EXPECT_TRUE(Near(VectorNd(err_expected.tail(5)), err1, kPrec));
  EXPECT_TRUE(Near(VectorNd(errd_expected.tail(5)), errd1, kPrec));
  Vector2d coefficients;
  cs.getBaumgarteStabilizationCoefficients(ry, coefficients);
  EXPECT_NEAR(coefficients[0], 10., kPrec);
  EXPECT_NEAR(coefficients[1], 10., kPrec);
  cs.calcBaumgarteStabilizationForces(ry, s.dba.model, err1, errd1, bg);
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(bg[i], -2. * 10. * errd1[i] - 10. * 10. * err1[i], kPrec) << i;
  EXPECT_EQ(cs.getGroupSize(0), 5u);
  EXPECT_EQ(cs.getGroupType(0), ConstraintTypeLoop);
}

// The row behind that velocity error, entry by entry: the axis z of link 1's end frame
// P, at r_P = (sin(pi/3), -cos(pi/3), 0), becomes [z; -E (r_P x z)] = [z; (-1/2, sqrt(3)/2,
// 0)] in base coordinates, so that G(9, .) has 1/2, -sqrt(3)/2 and -3/2 on link 1's x, y
// and z-rotation columns, the opposite linear entries and 1 on link 2's, and -sin(pi/6)
// on link 2's x rotation (its axis leans out of the plane by link 2's y angle).
TEST(RbdlLoopValues, PendulumJacobianRowOfARotationalAxis) {
  PendulumState s;
  MatrixNd G = MatrixNd::Zero(s.dba.cs.size(), 12);
  CalcConstraintsJacobian(s.dba.model, s.q, s.dba.cs, G, true);
  const double h = std::sqrt(3.) / 2.;
  VectorNd expected = VectorNd::Zero(12);
  expected[0] = 0.5;
  expected[1] = -h;
  expected[3] = -1.5;
  expected[6] = -0.5;
  expected[7] = h;
  expected[9] = 1.;
  expected[11] = -0.5;
  EXPECT_TRUE(Near(expected, VectorNd(G.row(9).transpose()), kPrec)) << G.row(9);
  // Translational rows are the plain P-axes in base coordinates.
  EXPECT_NEAR(G(5, 0), -0.5, kPrec);  // x of P = (cos, sin, 0): -cos(pi/3) on link 1's x
  EXPECT_NEAR(G(5, 6), 0.5, kPrec);
}

// RBDL's gamma for a rotational row: -a . (A_S - A_P) - (V_P x a) . (V_S - V_P) at
// qdd = 0 with a = [E w; E (v - r_P x w)] (crossm the spatial cross product of the 6D
// point velocity at P). Checked on a moving state of the same pendulum against that
// expression evaluated with the kinematics functions.
TEST(RbdlLoopValues, PendulumGammaOfARotationalAxis) {
  PendulumState s;
  Model& model = s.dba.model;
  VectorNd qd(12);
  qd << 2., -1., 0.5, 1.5, 0., 0., 0.3, -0.7, 0., -2., 1., 0.4;
  const VectorNd zero = VectorNd::Zero(12);
  ConstraintSet& cs = s.dba.cs;
  CalcConstrainedSystemVariables(model, s.q, qd, s.tau, cs);
  const SpatialTransform& Xp = s.dba.X_p2;
  const unsigned int p = s.dba.idB1, b = s.dba.idB2;
  const Matrix3d E = CalcBodyWorldOrientation(model, s.q, p, true).transpose() * Xp.E;
  const Vector3d r = CalcBodyToBaseCoordinates(model, s.q, p, Xp.r, false);
  const SpatialVector Vp = CalcPointVelocity6D(model, s.q, qd, p, Xp.r, true);
  const SpatialVector Vs = CalcPointVelocity6D(model, s.q, qd, b, Vector3d::Zero(), false);
  const SpatialVector Ap = CalcPointAcceleration6D(model, s.q, qd, zero, p, Xp.r, true);
  const SpatialVector As =
      CalcPointAcceleration6D(model, s.q, qd, zero, b, Vector3d::Zero(), false);
  const Vector3d z(0., 0., 1.);
  SpatialVector a;
  a << E * z, -(E * r.cross(z));
  const Vector3d w = Vp.head<3>(), v = Vp.tail<3>(), aw = a.head<3>(), av = a.tail<3>();
  SpatialVector a_rate;
  a_rate << w.cross(aw), v.cross(aw) + w.cross(av);
  const double gamma = -a.dot(As - Ap) - a_rate.dot(Vs - Vp);
  // Without the mixing (a = [E z; 0] turning with link 1 only) gamma would differ.
  SpatialVector a_plain, a_plain_rate;
  a_plain << E * z, Vector3d::Zero();
  a_plain_rate << w.cross(Vector3d(E * z)), Vector3d::Zero();
  const double gamma_plain = -a_plain.dot(As - Ap) - a_plain_rate.dot(Vs - Vp);
  EXPECT_GT(std::fabs(gamma - gamma_plain), 1.);
  EXPECT_NEAR(cs.gamma[9], gamma, 1e-10);
}

// RBDL's statics check: with the joint-coordinate inverse-dynamics torques the absolute
// pendulum does not accelerate, and calcForces reports for "RyLink1" the gravity wrench
// of link 2 about P (plus link 2's y torque), in base coordinates at the frame origins
// or in the frames on the bodies.
TEST(RbdlLoopValues, PendulumCalcForcesInBothFrames) {
  PendulumState s;
  PendulumAbsoluteCoordinates& dba = s.dba;
  Model& model = dba.model;
  VectorNd qdd(12), qd = VectorNd::Zero(12);
  ForwardDynamicsConstraintsDirect(model, s.q, qd, s.tau, dba.cs, qdd);
  EXPECT_LT(qdd.lpNorm<Eigen::Infinity>(), kPrec);

  const unsigned int ry = dba.cs.getGroupIndexByName("RyLink1");
  std::vector<unsigned int> ids;
  std::vector<SpatialTransform> frames;
  std::vector<SpatialVector> forces;
  dba.cs.calcForces(ry, model, s.q, qd, ids, frames, forces, true);

  const Vector3d com = CalcBodyToBaseCoordinates(model, s.q, dba.idB2, Vector3d(0.5, 0., 0.));
  const Vector3d fp = dba.joint.m2 * model.gravity;
  const Vector3d tp = (com - s.r020).cross(fp);
  SpatialVector fp0;
  fp0 << tp, fp;
  const Matrix3d Ep0 = CalcBodyWorldOrientation(model, s.q, dba.idB1).transpose();
  const Matrix3d Es0 = CalcBodyWorldOrientation(model, s.q, dba.idB2).transpose();
  SpatialVector fpP;
  fpP << Ep0.transpose() * tp, Ep0.transpose() * fp;
  fpP[1] += s.tau[10];
  fp0 << Ep0 * fpP.head<3>(), Ep0 * fpP.tail<3>();
  const SpatialVector fs0 = -fp0;
  SpatialVector fsS;
  fsS << Es0.transpose() * fs0.head<3>(), Es0.transpose() * fs0.tail<3>();

  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids[0], 0u);
  EXPECT_EQ(ids[1], 0u);
  EXPECT_TRUE(
      Near(CalcBodyToBaseCoordinates(model, s.q, dba.idB1, dba.X_p2.r), frames[0].r, kPrec));
  EXPECT_TRUE(
      Near(CalcBodyToBaseCoordinates(model, s.q, dba.idB2, dba.X_s2.r), frames[1].r, kPrec));
  for (int k = 0; k < 2; ++k)
    EXPECT_TRUE(Near(Matrix3d(Matrix3d::Identity()), frames[k].E, kPrec));
  EXPECT_TRUE(Near(fp0, forces[0], kPrec));
  EXPECT_TRUE(Near(fs0, forces[1], kPrec));

  dba.cs.calcForces(ry, model, s.q, qd, ids, frames, forces, false);
  EXPECT_EQ(ids[0], dba.idB1);
  EXPECT_EQ(ids[1], dba.idB2);
  EXPECT_TRUE(Near(dba.X_p2.r, frames[0].r, kPrec));
  EXPECT_TRUE(Near(dba.X_s2.r, frames[1].r, kPrec));
  EXPECT_TRUE(Near(fpP, forces[0], kPrec));
  EXPECT_TRUE(Near(fsS, forces[1], kPrec));
}

// RBDL's TestExtendedConstraintFunctionsContact: a planar box (x, y, rotation z) at 60
// degrees on two corner contacts. calcForces reports the body's share at the body point
// and the ground's as a pure force in the ground frame, at the base origin, in both modes.
TEST(RbdlContactValues, BoxCalcForcesErrorsAndImpulses) {
  Model model;
  model.gravity = Vector3d(0., -9.81, 0.);
  const double m1 = 1.;
  const unsigned int box = model.AddBody(
      0, SpatialTransform(),
      Joint(SpatialVector(0., 0., 0., 1., 0., 0.), SpatialVector(0., 0., 0., 0., 1., 0.),
            SpatialVector(0., 0., 1., 0., 0., 0.)),
      Body(m1, Vector3d::Zero(), Matrix3d::Identity()));
  ConstraintSet cs;
  cs.AddContactConstraint(box, Vector3d(-0.5, 0., 0.), Vector3d(0., 1., 0.), "LeftCorner");
  cs.AddContactConstraint(box, Vector3d(-0.5, 0., 0.), Vector3d(1., 0., 0.));
  cs.AddContactConstraint(box, Vector3d(0.5, 0., 0.), Vector3d(0., 1., 0.), "RightCorner");
  cs.Bind(model);
  VectorNd q = VectorNd::Zero(3), qd(3), qdd(3);
  const VectorNd tau = VectorNd::Zero(3);
  q[2] = M_PI / 3.;
  CalcAssemblyQDot(model, q, VectorNd::Zero(3), cs, qd, VectorNd::Ones(3));
  ForwardDynamicsConstraintsDirect(model, q, qd, tau, cs, qdd);
  const unsigned int left = cs.getGroupIndexByName("LeftCorner");
  EXPECT_EQ(cs.getGroupSize(0), 2u);
  EXPECT_EQ(cs.getGroupSize(1), 1u);

  std::vector<unsigned int> ids;
  std::vector<SpatialTransform> frames;
  std::vector<SpatialVector> forces;
  cs.calcForces(left, model, q, qd, ids, frames, forces);
  EXPECT_EQ(ids[0], box);
  EXPECT_EQ(ids[1], 0u);
  EXPECT_TRUE(Near(Vector3d(-0.5, 0., 0.), frames[0].r, kPrec));
  EXPECT_TRUE(Near(Vector3d(Vector3d::Zero()), frames[1].r, kPrec));
  for (int k = 0; k < 2; ++k)
    EXPECT_TRUE(Near(Matrix3d(Matrix3d::Identity()), frames[k].E, kPrec));
  EXPECT_NEAR(forces[0][4], 9.81 * m1 * 0.5 * std::cos(q[2]), kPrec);
  EXPECT_NEAR(forces[1][4], -9.81 * m1 * 0.5, kPrec);

  VectorNd q_err = q, qd_err = qd, err, errd, bg;
  q_err[0] += 1.;
  qd_err[0] += 1.;
  cs.calcPositionError(left, model, q_err, err, true);
  cs.calcVelocityError(left, model, q, qd_err, errd, true);
  EXPECT_NEAR(err[0], 0., kPrec);  // contacts have no position level
  EXPECT_NEAR(err[1], 0., kPrec);
  EXPECT_NEAR(errd[0], 0., kPrec);
  EXPECT_NEAR(errd[1], 1., kPrec);
  Vector2d coefficients;
  cs.getBaumgarteStabilizationCoefficients(left, coefficients);
  EXPECT_NEAR(coefficients[0], 10., kPrec);
  EXPECT_NEAR(coefficients[1], 10., kPrec);
  EXPECT_FALSE(cs.isBaumgarteStabilizationEnabled(left));
  cs.calcBaumgarteStabilizationForces(left, model, err, errd, bg);
  EXPECT_NEAR(bg[1], -2. * coefficients[0] * errd[1], kPrec);

  cs.calcForces(left, model, q, qd, ids, frames, forces, true, true);
  EXPECT_EQ(ids[0], 0u);
  EXPECT_EQ(ids[1], 0u);
  EXPECT_TRUE(Near(Vector3d(rotz(q[2]).transpose() * Vector3d(-0.5, 0., 0.)), frames[0].r, kPrec));
  EXPECT_TRUE(Near(Vector3d(Vector3d::Zero()), frames[1].r, kPrec));
  EXPECT_NEAR(forces[0][4], 9.81 * m1 * 0.5, kPrec);
  EXPECT_NEAR(forces[1][4], -9.81 * m1 * 0.5, kPrec);

  // Impulses: the box hits the ground at (2, -1) m/s and stops; by symmetry each corner
  // takes half of the vertical impulse, the left one all of the horizontal one.
  q.setZero();
  qd.setZero();
  qd[0] = 2.;
  qd[1] = -1.;
  VectorNd qd_plus(3);
  ComputeConstraintImpulsesDirect(model, q, qd, cs, qd_plus);
  EXPECT_LT(qd_plus.lpNorm<Eigen::Infinity>(), kPrec);
  std::vector<SpatialVector> impulses;
  cs.calcImpulses(0, model, q, qd_plus, ids, frames, impulses, false, false);
  EXPECT_TRUE(Near(SpatialVector(0., 0., 0., -2. * m1, 0.5 * m1, 0.), impulses[0], kPrec));
  EXPECT_TRUE(Near(SpatialVector(0., 0., 0., 2. * m1, -0.5 * m1, 0.), impulses[1], kPrec));
  cs.calcImpulses(1, model, q, qd_plus, ids, frames, impulses, false, false);
  EXPECT_TRUE(Near(SpatialVector(0., 0., 0., 0., 0.5 * m1, 0.), impulses[0], kPrec));
  EXPECT_TRUE(Near(SpatialVector(0., 0., 0., 0., -0.5 * m1, 0.), impulses[1], kPrec));
}

namespace {

/// RBDL's planar four-bar linkage: two chains of 2 m links (2 kg) from the base origin,
/// the second ending in a massless body, closed by a loop constraint (x, y and the z
/// rotation, Baumgarte on, user id 7) between the first chain's tip and that body.
struct FourBarLinkage {
  Model model;
  ConstraintSet cs;
  unsigned int idB1 = 0, idB2 = 0, idB3 = 0, idB4 = 0, idB5 = 0;
  const double l1 = 2., l2 = 2., m1 = 2., m2 = 2.;
  const SpatialTransform X_p = Xtrans(Vector3d(2., 0., 0.)), X_s = Xtrans(Vector3d::Zero());
  FourBarLinkage() {
    const Body link1(m1, Vector3d(0.5 * l1, 0., 0.), Vector3d(0., 0., m1 * l1 * l1 / 3.));
    const Body link2(m2, Vector3d(0.5 * l2, 0., 0.), Vector3d(0., 0., m2 * l2 * l2 / 3.));
    const Body virtual_body(0., Vector3d::Zero(), Vector3d::Zero());
    const Joint rz(JointTypeRevoluteZ);
    idB1 = model.AddBody(0, Xtrans(Vector3d::Zero()), rz, link1);
    idB2 = model.AddBody(idB1, Xtrans(Vector3d(l1, 0., 0.)), rz, link2);
    idB3 = model.AddBody(0, Xtrans(Vector3d::Zero()), rz, link1);
    idB4 = model.AddBody(idB3, Xtrans(Vector3d(l1, 0., 0.)), rz, link2);
    idB5 = model.AddBody(idB4, Xtrans(Vector3d(l2, 0., 0.)), rz, virtual_body);
    cs.AddLoopConstraint(idB2, idB5, X_p, X_s, SpatialVector(0, 0, 0, 1, 0, 0), true, 0.1,
                         "LoopXY_Rz", 7);
    cs.AddLoopConstraint(idB2, idB5, X_p, X_s, SpatialVector(0, 0, 0, 0, 1, 0));
    cs.AddLoopConstraint(idB2, idB5, X_p, X_s, SpatialVector(0, 0, 1, 0, 0, 0));
    cs.Bind(model);
  }
  /// RBDL's expected error: the P-frame offset of S and sin of the angle mismatch.
  Vector3d expectedError(const VectorNd& q) {
    const Vector3d pos1 = CalcBodyToBaseCoordinates(model, q, idB2, X_p.r, true);
    const Vector3d pos2 = CalcBodyToBaseCoordinates(model, q, idB5, X_s.r, true);
    const Matrix3d rot_p = CalcBodyWorldOrientation(model, q, idB2, true).transpose() * X_p.E;
    const Vector3d offset = rot_p.transpose() * (pos2 - pos1);
    return Vector3d(offset[0], offset[1], std::sin(-q[0] - q[1] + q[2] + q[3] + q[4]));
  }
};

}  // namespace

// RBDL's TestFourBarLinkageConstraintErrors, ConstraintJacobian and VelocityErrors.
TEST(RbdlLoopValues, FourBarErrorsJacobianAndVelocityErrors) {
  FourBarLinkage f;
  EXPECT_EQ(f.cs.getGroupIndexByName("LoopXY_Rz"), 0u);
  EXPECT_EQ(f.cs.getGroupIndexById(7), 0u);
  EXPECT_EQ(f.cs.getGroupIndexByAssignedId(0), 0u);
  VectorNd err(3), q(5);
  const double p = M_PI;
  const double states[4][5] = {{0., 0., 0., 0., 0.},
                               {p * 3 / 4, -p, p - p * 3 / 4, p, 0.},
                               {0., 0., p + 0.1, 0., 0.},
                               {0.8, -0.4, p - 0.8, 0.4, 0.}};
  for (const auto& state : states) {
    for (int i = 0; i < 5; ++i)
      q[i] = state[i];
    CalcConstraintsPositionError(f.model, q, f.cs, err, true);
    EXPECT_TRUE(Near(f.expectedError(q), err, kPrec)) << q.transpose();
  }
  // The second state has the angle error sin(-pi/2) = -1 and no offset along y.
  for (int i = 0; i < 5; ++i)
    q[i] = states[1][i];
  CalcConstraintsPositionError(f.model, q, f.cs, err, true);
  EXPECT_NEAR(err[1], 0., kPrec);
  EXPECT_NEAR(err[2], -1., kPrec);

  // Consistent velocities at three closed configurations satisfy G qd = 0.
  const double closed[3][5] = {{0., 0., 0., 0., 0.},
                               {0.5 * p, 0., 0.5 * p, 0., 0.},
                               {p * 3 / 4, -0.5 * p, p / 4, 0.5 * p, 0.}};
  const double speeds[3][5] = {
      {-1., -1., -1., -1., 0.}, {-1., -1., -1., -1., 0.}, {-1., -1., -2., 1., -1.}};
  MatrixNd G(3, 5);
  VectorNd qd(5), errd(3);
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 5; ++i)
      q[i] = closed[k][i], qd[i] = speeds[k][i];
    q[4] = q[0] + q[1] - q[2] - q[3];
    G.setZero();
    CalcConstraintsJacobian(f.model, q, f.cs, G, true);
    EXPECT_LT((G * qd).norm(), kPrec) << k;
  }
  CalcConstraintsVelocityError(f.model, q, qd, f.cs, errd, true);
  EXPECT_LT(errd.norm(), kPrec);
  qd << -1., -1., 0., 0., 0.;  // not consistent: the error is G qd
  CalcConstraintsVelocityError(f.model, q, qd, f.cs, errd, true);
  EXPECT_TRUE(Near(VectorNd(G * qd), errd, kPrec));
  EXPECT_GT(errd.norm(), 0.1);
}

// The Sinew alternative, axes fixed in P: the rotational row of the pendulum is [z; 0]
// (0 and -1 where RBDL has 1/2 and -3/2), its velocity error for the 2 m/s shift is 0, and
// the statics wrench reported by calcForces is the same.
TEST(RbdlLoopValues, AxesFixedInPredecessorAlternative) {
  PendulumState s;
  for (const auto& loop : s.dba.cs.loopConstraints)
    loop->setAxisConvention(LoopAxisConvention::FixedInPredecessor);
  EXPECT_EQ(s.dba.cs.loopConstraints[0]->getAxisConvention(),
            LoopAxisConvention::FixedInPredecessor);
  MatrixNd G = MatrixNd::Zero(s.dba.cs.size(), 12);
  CalcConstraintsJacobian(s.dba.model, s.q, s.dba.cs, G, true);
  VectorNd expected = VectorNd::Zero(12);
  expected[3] = -1.;
  expected[9] = 1.;
  expected[11] = -0.5;
  EXPECT_TRUE(Near(expected, VectorNd(G.row(9).transpose()), kPrec)) << G.row(9);
  VectorNd qd_err = VectorNd::Zero(12), errd(s.dba.cs.size());
  qd_err[0] = 2.;
  CalcConstraintsVelocityError(s.dba.model, s.q, qd_err, s.dba.cs, errd, true);
  EXPECT_NEAR(errd[9], 0., kPrec);

  PendulumState rbdl;
  VectorNd qdd(12);
  const VectorNd zero = VectorNd::Zero(12);
  std::vector<unsigned int> ids;
  std::vector<SpatialTransform> frames;
  std::vector<SpatialVector> fixed_forces, rbdl_forces;
  ForwardDynamicsConstraintsDirect(s.dba.model, s.q, zero, s.tau, s.dba.cs, qdd);
  s.dba.cs.calcForces(1, s.dba.model, s.q, zero, ids, frames, fixed_forces, true);
  ForwardDynamicsConstraintsDirect(rbdl.dba.model, rbdl.q, zero, rbdl.tau, rbdl.dba.cs, qdd);
  rbdl.dba.cs.calcForces(1, rbdl.dba.model, rbdl.q, zero, ids, frames, rbdl_forces, true);
  EXPECT_TRUE(Near(rbdl_forces[1], fixed_forces[1], 1e-10));
  EXPECT_GT((rbdl.dba.cs.force - s.dba.cs.force).norm(), 0.1);  // the multipliers differ
}
