// Checks the conventions stated in docs/conventions.md against the library, so
// that the page cannot drift from the code (ctest: docs_conventions).
#include <rbdl/rbdl.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  if (!ok) ++failures;
}

Body testBody(double mass) {
  return Body(mass, Vector3d(0.5, 0., 0.), Vector3d(0.01, 0.05, 0.05));
}

void spatialAlgebra() {
  check(Joint(JointTypeRevoluteZ).mJointAxes[0] == SpatialVector(0, 0, 1, 0, 0, 0),
        "spatial vectors are [angular; linear]: RevoluteZ has the axis (0 0 1 0 0 0)");
  check(
      Joint(JointTypePrismatic, Vector3d(1, 0, 0)).mJointAxes[0] == SpatialVector(0, 0, 0, 1, 0, 0),
      "a prismatic joint along x has the axis (0 0 0 1 0 0)");
  const Vector3d r(0.3, -0.2, 0.5);
  const SpatialTransform X = Xrotz(0.7) * Xtrans(r);
  SpatialMatrix expected = SpatialMatrix::Zero();
  expected.topLeftCorner<3, 3>() = X.E;
  expected.bottomRightCorner<3, 3>() = X.E;
  expected.bottomLeftCorner<3, 3>() = -X.E * VectorCrossMatrix(X.r);
  check((X.toMatrix() - expected).norm() < 1e-14, "X.toMatrix() = [E 0; -E rx E]");
  check((X.E - rotz(0.7)).norm() < 1e-14 && (X.r - r).norm() < 1e-14,
        "Xrotz(a) * Xtrans(r) has E = rotz(a) and r = r (translate, then rotate)");
  check((rotz(M_PI / 2) * Vector3d(1, 0, 0) - Vector3d(0, -1, 0)).norm() < 1e-14,
        "rotz(a) gives the coordinates in a frame turned by +a about z");
  // Quaternion rates: timeStep takes the angular velocity in the parent frame, omegaToQDot
  // in body coordinates; both must give dE/dt = -[omega_body]x E.
  const Quaternion quat = Quaternion::fromAxisAngle(Vector3d(1, 0, 0), 1.2);
  const Vector3d omega_parent(0.3, -0.5, 0.8);
  const Matrix3d E = quat.toMatrix();
  const Vector3d omega_body = E * omega_parent;
  const Matrix3d E_rate = -VectorCrossMatrix(omega_body) * E;
  const double dt = 1e-7;
  Quaternion stepped = quat;
  stepped = stepped.timeStep(omega_parent, dt);
  const Quaternion by_rate(Vector4d(quat + dt * quat.omegaToQDot(omega_body)));
  check(((stepped.toMatrix() - E) / dt - E_rate).norm() < 1e-5 &&
            ((by_rate.toMatrix() - E) / dt - E_rate).norm() < 1e-5,
        "timeStep takes omega in the parent frame, omegaToQDot omega in body coordinates");
  const SpatialVector f(0.1, 0.2, 0.3, 1, 2, 3);
  check((X.applyAdjoint(f) - X.toMatrixAdjoint() * f).norm() < 1e-14,
        "applyAdjoint transforms forces with [E -E rx; 0 E]");
}

void quaternionsAndFloatingBase() {
  Model model;
  const unsigned int b =
      model.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), testBody(2.), "box");
  check(model.q_size == 7 && model.qdot_size == 6, "a floating base has q_size 7, qdot_size 6");
  check(model.mJoints[b].q_index == 3 && model.multdof3_w_index[b] == 6,
        "the quaternion's x, y, z sit at q_index, w at the end of q");
  VectorNd q = VectorNd::Zero(7), qd(6);
  const Quaternion quat = Quaternion::fromAxisAngle(Vector3d(1, 1, 0).normalized(), 0.8);
  model.SetQuaternion(b, quat, q);
  check(q[3] == quat[0] && q[4] == quat[1] && q[5] == quat[2] && q[6] == quat[3],
        "Quaternion stores (x, y, z, w)");
  qd << 0.3, -0.1, 0.2, 0.4, -0.5, 0.6;
  UpdateKinematics(model, q, qd, VectorNd::Zero(6));
  const Matrix3d E = CalcBodyWorldOrientation(model, q, b, false);
  check((E - quat.toMatrix()).norm() < 1e-12,
        "Quaternion::toMatrix() is the base-to-body rotation E of its joint");
  check((model.v[b].head<3>() - qd.segment<3>(3)).norm() < 1e-12,
        "the qdot of a spherical joint is the angular velocity in body coordinates");
  const Vector3d origin = CalcBodyToBaseCoordinates(model, q, b, Vector3d::Zero(), false);
  const Vector3d base_vector(0.2, 0.4, -1.0);
  check((CalcBaseToBodyCoordinates(model, q, b, Vector3d(origin + base_vector), false) -
         E * base_vector)
                .norm() < 1e-12,
        "CalcBodyWorldOrientation returns E with v_body = E v_base");
}

void jacobianFrames() {
  Model model;
  const unsigned int a1 =
      model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), testBody(1.), "a1");
  const unsigned int a2 =
      model.AddBody(a1, Xtrans(Vector3d(1, 0, 0)), Joint(JointTypeRevoluteY), testBody(1.), "a2");
  const unsigned int a3 = model.AddBody(a2, Xrotx(0.4) * Xtrans(Vector3d(1, 0, 0)),
                                        Joint(SpatialVector(0, 0, 0, 0, 1, 0)), testBody(1.), "a3");
  const unsigned int tip =
      model.AddBody(a3, Xtrans(Vector3d(0.2, 0.1, 0)), Joint(JointTypeFixed), testBody(1.), "tip");
  VectorNd q(3), qd(3);
  q << 0.3, -0.7, 0.25;
  qd << 0.9, -0.4, 0.6;
  const Vector3d point(0.1, -0.2, 0.3);
  for (unsigned int id : {a3, tip}) {
    MatrixNd G3 = MatrixNd::Zero(3, 3), G6 = MatrixNd::Zero(6, 3), GB = MatrixNd::Zero(6, 3);
    CalcPointJacobian(model, q, id, point, G3);
    CalcPointJacobian6D(model, q, id, point, G6);
    CalcBodySpatialJacobian(model, q, id, GB);
    const Vector3d v_point = CalcPointVelocity(model, q, qd, id, point);
    const SpatialVector v_point6 = CalcPointVelocity6D(model, q, qd, id, point);
    const double h = 1e-7;
    const Vector3d p0 = CalcBodyToBaseCoordinates(model, q, id, point);
    const Vector3d p1 = CalcBodyToBaseCoordinates(model, VectorNd(q + h * qd), id, point);
    check(((p1 - p0) / h - v_point).norm() < 1e-5 && (G3 * qd - v_point).norm() < 1e-12,
          "CalcPointJacobian: G qdot = d/dt of the point's base coordinates");
    UpdateKinematics(model, q, qd, VectorNd::Zero(3));
    const Matrix3d E = CalcBodyWorldOrientation(model, q, id, false);
    // The spatial velocity of body id in its own coordinates (a fixed body moves with a3).
    const SpatialTransform to_body =
        id == tip ? model.mFixedBodies[tip - model.fixed_body_discriminator].mParentTransform
                  : SpatialTransform();
    const SpatialVector v_body = to_body.apply(model.v[a3]);
    check((G6 * qd - v_point6).norm() < 1e-12 &&
              (v_point6.head<3>() - E.transpose() * v_body.head<3>()).norm() < 1e-12 &&
              (v_point6.tail<3>() - v_point).norm() < 1e-12,
          "CalcPointJacobian6D: G qdot = [omega; v_point] in base coordinates");
    check((GB * qd - v_body).norm() < 1e-12,
          "CalcBodySpatialJacobian: G qdot = spatial velocity in body coordinates");
  }
  MatrixNd G = MatrixNd::Constant(3, 3, 7.);
  CalcPointJacobian(model, q, a1, point, G);
  check(G(0, 1) == 7. && G(0, 2) == 7., "the Jacobians leave the other columns untouched");

  // Data form: same result, the Model's own state untouched.
  VectorNd tau = VectorNd::Zero(3), qdd_model(3), qdd_data(3);
  ForwardDynamics(model, q, qd, tau, qdd_model);
  const SpatialVector v_before = model.v[a3];
  Data data(model);
  const Model& shared = model;
  ForwardDynamics(shared, data, VectorNd(0.5 * q), qd, tau, qdd_data);
  check(model.v[a3] == v_before && (data.v[a3] - model.v[a3]).norm() > 1e-6,
        "the (const Model&, Data&) form writes only into the Data");
  ForwardDynamics(shared, data, q, qd, tau, qdd_data);
  check((qdd_data - qdd_model).norm() < 1e-13, "the Data form equals the RBDL form");
}

void jointsAndForces() {
  Model euler;
  const unsigned int b =
      euler.AddBody(0, SpatialTransform(), Joint(JointTypeEulerZYX), testBody(1.), "e");
  VectorNd q(3);
  q << 0.3, -0.4, 0.9;
  check(
      (CalcBodyWorldOrientation(euler, q, b) - rotx(q[2]) * roty(q[1]) * rotz(q[0])).norm() < 1e-12,
      "EulerZYX: E = rotx(q2) roty(q1) rotz(q0)");

  check(Model().gravity == Vector3d(0, -9.81, 0), "the default gravity is (0, -9.81, 0)");

  Model free_body;
  free_body.gravity.setZero();
  const Body box(2., Vector3d::Zero(), Vector3d(0.1, 0.2, 0.3));
  const unsigned int fb =
      free_body.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), box, "b");
  VectorNd qf = VectorNd::Zero(7), qdf = VectorNd::Zero(6), tau = VectorNd::Zero(6), qdd(6);
  qf << 2., 1., -1., 0., 0., 0., 1.;  // the centre of mass at (2, 1, -1)
  const Vector3d force(0, 0, 3.), at(2., 1., -1.);
  const Vector3d moment = at.cross(force);
  std::vector<SpatialVector> f_ext(free_body.mBodies.size(), SpatialVector::Zero());
  f_ext[fb] << moment, force;
  ForwardDynamics(free_body, qf, qdf, tau, qdd, &f_ext);
  check((qdd.head<3>() - force / box.mMass).norm() < 1e-12 && qdd.tail<3>().norm() < 1e-12,
        "f_ext[i] = [p x F; F] (base coordinates, base origin) is the force F at p on body i");
}

void constraintSigns() {
  // A 2 kg slider on a vertical prismatic joint (gravity -y) on a contact with normal +y.
  Model model;
  const unsigned int s =
      model.AddBody(0, SpatialTransform(), Joint(JointTypePrismatic, Vector3d(0, 1, 0)),
                    Body(2., Vector3d::Zero(), Vector3d(0.1, 0.1, 0.1)), "s");
  const double weight = 2. * 9.81;
  VectorNd q = VectorNd::Zero(1), qd = VectorNd::Zero(1), tau = VectorNd::Zero(1), qdd(1);
  std::vector<unsigned int> ids;
  std::vector<SpatialTransform> frames;
  std::vector<SpatialVector> forces;

  ConstraintSet contact;
  contact.AddContactConstraint(s, Vector3d::Zero(), Vector3d(0, 1, 0), "floor");
  contact.Bind(model);
  ForwardDynamicsConstraintsDirect(model, q, qd, tau, contact, qdd);
  check(std::fabs(contact.force[0] - weight) < 1e-10 && std::fabs(qdd[0]) < 1e-12,
        "contact: lambda = +m g for an upward normal (H qdd = tau - C + G^T lambda)");
  contact.calcForces(0, model, q, qd, ids, frames, forces);
  check(ids[0] == s && ids[1] == 0 && std::fabs(forces[0][4] - weight) < 1e-10 &&
            std::fabs(forces[1][4] + weight) < 1e-10,
        "calcForces: lambda n on the body, -lambda n on the ground");

  VectorNd qd_minus(1), qd_plus(1);
  qd_minus << -1.;
  ComputeConstraintImpulsesDirect(model, q, qd_minus, contact, qd_plus);
  check(std::fabs(qd_plus[0]) < 1e-12 && std::fabs(contact.impulse[0] + 2.) < 1e-12,
        "impulse: H qd+ = H qd- - G^T Lambda (Lambda = -2 N s stops 2 kg at -1 m/s)");
  contact.calcImpulses(0, model, q, qd_plus, ids, frames, forces);
  check(std::fabs(forces[0][4] - 2.) < 1e-12,
        "calcImpulses reports -Lambda, the impulse on the body");

  ConstraintSet loop;
  loop.AddLoopConstraint(0, s, SpatialTransform(), SpatialTransform(),
                         SpatialVector(0, 0, 0, 0, 1, 0));
  loop.Bind(model);
  ForwardDynamicsConstraintsDirect(model, q, qd, tau, loop, qdd);
  check(std::fabs(loop.force[0] - weight) < 1e-10,
        "loop: lambda is the force along the axis on the successor");

  // Loop frames: X.E rotates frame coordinates into body coordinates.
  Model turning;
  const unsigned int t =
      turning.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), testBody(1.), "t");
  ConstraintSet frame;
  frame.AddLoopConstraint(0, t, Xrotz(0.5), SpatialTransform(), SpatialVector(0, 0, 1, 0, 0, 0));
  frame.Bind(turning);
  VectorNd err(1), qt(1);
  qt << -0.5;
  CalcConstraintsPositionError(turning, qt, frame, err);
  const double err_at_minus = err[0];
  qt << 0.5;
  CalcConstraintsPositionError(turning, qt, frame, err);
  check(std::fabs(err_at_minus) < 1e-12 && std::fabs(err[0]) > 0.1,
        "a loop frame with E = rotz(0.5) is turned by -0.5 rad relative to its body");
}

}  // namespace

int main() {
  spatialAlgebra();
  quaternionsAndFloatingBase();
  jacobianFrames();
  jointsAndForces();
  constraintSigns();
  std::printf("%s (%d failed)\n", failures ? "conventions: FAILED" : "conventions: ok", failures);
  return failures ? 1 : 0;
}
