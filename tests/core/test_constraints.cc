// Constraint sets: solver agreement, constraint satisfaction over long
// integrations, static physics, loops vs trees, custom constraints,
// impulses, inverse dynamics, assembly and bad input.
#include "error_message.h"
#include <thread>

#include "planar_human12.h"
#include "test_helpers.h"

using namespace sinew_test;

namespace {

const SpatialVector kTx(0, 0, 0, 1, 0, 0), kTy(0, 0, 0, 0, 1, 0), kTz(0, 0, 0, 0, 0, 1);
const SpatialVector kRx(1, 0, 0, 0, 0, 0), kRy(0, 1, 0, 0, 0, 0), kRz(0, 0, 1, 0, 0, 0);

/// A system to test: model, bound constraint set and a consistent state.
struct System {
  Model model;
  ConstraintSet cs;
  VectorNd q, qd, tau;
  bool contacts_only = false;
};

/// Floating box on three ground contacts with a random tree hanging on it.
System boxOnThreeContacts() {
  System s;
  std::mt19937 rng(3);
  s.model.gravity = Vector3d(0., 0., -9.81);
  const unsigned int box =
      s.model.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase),
                      Body(5., Vector3d(0.1, 0.05, 0.2), Vector3d(0.2, 0.3, 0.25)), "box");
  unsigned int parent = box;
  for (int k = 0; k < 4; ++k)
    parent = s.model.AddBody(parent, randomTransform(rng), makeJoint(JointKind::Revolute, rng),
                             randomBody(rng), "arm" + std::to_string(k));
  s.cs.AddContactConstraint(box, Vector3d(0.5, 0.0, 0.), Vector3d(0., 0., 1.), "front");
  s.cs.AddContactConstraint(box, Vector3d(-0.3, 0.4, 0.), Vector3d(0., 0., 1.), "left");
  s.cs.AddContactConstraint(box, Vector3d(-0.3, -0.4, 0.), Vector3d(0., 0., 1.), "right");
  s.cs.Bind(s.model);
  s.q = VectorNd::Zero(s.model.q_size);
  s.q[s.model.multdof3_w_index[box]] = 1.;
  s.q.segment(6, 4) = randomVector(4, rng);  // the arm joints (w sits at the end of q)
  s.qd = VectorNd::Zero(s.model.qdot_size);
  s.qd.tail(4) = randomVector(4, rng);
  s.tau = randomVector(s.model.qdot_size, rng);
  s.tau.head(6).setZero();
  s.contacts_only = true;
  return s;
}

/// Planar four-bar linkage: three links on revolute joints, the third closed
/// to the ground at (d, 0) by a two-row loop constraint.
System fourBar(bool baumgarte) {
  System s;
  const double l1 = 1.0, l2 = 2.0, l3 = 1.5, d = 2.0;
  const Joint rz(JointTypeRevoluteZ);
  auto link = [](double l) {
    return Body(1.0, Vector3d(0.5 * l, 0., 0.), Vector3d(0.01, 0.1 * l, 0.1 * l));
  };
  const unsigned int b1 = s.model.AddBody(0, SpatialTransform(), rz, link(l1), "crank");
  const unsigned int b2 =
      s.model.AddBody(b1, Xtrans(Vector3d(l1, 0., 0.)), rz, link(l2), "coupler");
  const unsigned int b3 = s.model.AddBody(b2, Xtrans(Vector3d(l2, 0., 0.)), rz, link(l3), "rocker");
  const SpatialTransform ground(Matrix3d::Identity(), Vector3d(d, 0., 0.));
  const SpatialTransform tip(Matrix3d::Identity(), Vector3d(l3, 0., 0.));
  s.cs.AddLoopConstraint(0, b3, ground, tip, kTx, baumgarte, 0.05, "close");
  s.cs.AddLoopConstraint(0, b3, ground, tip, kTy, baumgarte, 0.05, "close");
  s.cs.Bind(s.model);
  VectorNd guess(3);
  guess << 1.2, -0.9, -1.8;
  s.q = VectorNd(3);
  CalcAssemblyQ(s.model, guess, s.cs, s.q, VectorNd::Ones(3));
  VectorNd qd0(3);
  qd0 << 1.0, 0., 0.;
  s.qd = VectorNd(3);
  CalcAssemblyQDot(s.model, s.q, qd0, s.cs, s.qd, VectorNd::Ones(3));
  s.tau = VectorNd::Zero(3);
  return s;
}

/// Slider-crank: crank and rod on revolute joints, a slider on a prismatic
/// x joint, the rod tip pinned to the slider.
System sliderCrank(bool baumgarte) {
  System s;
  const double r = 0.5, L = 1.5;
  const unsigned int crank =
      s.model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ),
                      Body(1., Vector3d(0.25, 0., 0.), Vector3d(0.01, 0.02, 0.02)), "crank");
  const unsigned int rod =
      s.model.AddBody(crank, Xtrans(Vector3d(r, 0., 0.)), Joint(JointTypeRevoluteZ),
                      Body(2., Vector3d(0.75, 0., 0.), Vector3d(0.01, 0.4, 0.4)), "rod");
  const unsigned int slider =
      s.model.AddBody(0, SpatialTransform(), Joint(kTx),
                      Body(3., Vector3d::Zero(), Vector3d(0.1, 0.1, 0.1)), "slider");
  const SpatialTransform rod_tip(Matrix3d::Identity(), Vector3d(L, 0., 0.));
  s.cs.AddLoopConstraint(slider, rod, SpatialTransform(), rod_tip, kTx, baumgarte, 0.05, "pin");
  s.cs.AddLoopConstraint(slider, rod, SpatialTransform(), rod_tip, kTy, baumgarte, 0.05, "pin");
  s.cs.Bind(s.model);
  VectorNd guess(3);
  guess << 0.7, -0.9, 1.6;
  s.q = VectorNd(3);
  CalcAssemblyQ(s.model, guess, s.cs, s.q, VectorNd::Ones(3));
  VectorNd qd0(3);
  qd0 << 2.0, 0., 0.;
  s.qd = VectorNd(3);
  CalcAssemblyQDot(s.model, s.q, qd0, s.cs, s.qd, VectorNd::Ones(3));
  s.tau = VectorNd::Zero(3);
  return s;
}

/// The planar human standing on its foot: heel (x and z normals) and toe (z).
System standingHuman() {
  System s;
  s.model = planarHuman12();
  const unsigned int foot = s.model.GetBodyId("foot");
  s.cs.AddContactConstraint(foot, Vector3d(-0.05, 0., -0.08), Vector3d(1., 0., 0.), "heel");
  s.cs.AddContactConstraint(foot, Vector3d(-0.05, 0., -0.08), Vector3d(0., 0., 1.), "heel");
  s.cs.AddContactConstraint(foot, Vector3d(0.2, 0., -0.08), Vector3d(0., 0., 1.), "toe");
  s.cs.Bind(s.model);
  s.q = VectorNd::Zero(12);
  s.q[1] = 0.9;
  s.q[3] = 0.2;   // hip flexion
  s.q[4] = -0.3;  // knee
  s.q[5] = 0.1;   // ankle
  s.q[6] = 0.1;   // lumbar
  s.qd = VectorNd::Zero(12);
  s.tau = VectorNd::Zero(12);
  s.contacts_only = true;
  return s;
}

double maxAbs(const VectorNd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.;
}

TEST(ConstrainedDynamics, AllSolversAgreeAndSatisfyTheConstraints) {
  std::vector<std::pair<std::string, System> > systems;
  systems.emplace_back("box on three contacts", boxOnThreeContacts());
  systems.emplace_back("four-bar", fourBar(false));
  systems.emplace_back("slider-crank", sliderCrank(false));
  systems.emplace_back("standing human", standingHuman());
  for (auto& entry : systems) {
    System& s = entry.second;
    const unsigned int n = s.model.qdot_size;
    VectorNd qdd_direct(n), qdd_range(n), qdd_null(n), qdd_kokkevis(n);
    ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, s.tau, s.cs, qdd_direct);
    const VectorNd lambda_direct = s.cs.force;
    EXPECT_TRUE(Near(s.cs.gamma, VectorNd(s.cs.G * qdd_direct), 1e-10)) << entry.first;
    // H qdd = tau - C + G^T lambda.
    EXPECT_TRUE(Near(VectorNd(s.cs.H * qdd_direct),
                     VectorNd(s.tau - s.cs.C + s.cs.G.transpose() * lambda_direct), 1e-10))
        << entry.first;
    ForwardDynamicsConstraintsRangeSpaceSparse(s.model, s.q, s.qd, s.tau, s.cs, qdd_range);
    EXPECT_TRUE(Near(qdd_direct, qdd_range, 1e-10)) << entry.first;
    EXPECT_TRUE(Near(lambda_direct, s.cs.force, 1e-10)) << entry.first;
    ForwardDynamicsConstraintsNullSpace(s.model, s.q, s.qd, s.tau, s.cs, qdd_null);
    EXPECT_TRUE(Near(qdd_direct, qdd_null, 1e-10)) << entry.first;
    EXPECT_TRUE(Near(lambda_direct, s.cs.force, 1e-10)) << entry.first;
    if (s.contacts_only) {
      ForwardDynamicsContactsKokkevis(s.model, s.q, s.qd, s.tau, s.cs, qdd_kokkevis);
      EXPECT_TRUE(Near(qdd_direct, qdd_kokkevis, 1e-10)) << entry.first;
      EXPECT_TRUE(Near(lambda_direct, s.cs.force, 1e-10)) << entry.first;
    }
    for (LinearSolver solver : {LinearSolverPartialPivLU, LinearSolverHouseholderQR}) {
      s.cs.SetSolver(solver);
      VectorNd qdd(n);
      ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, s.tau, s.cs, qdd);
      EXPECT_TRUE(Near(qdd_direct, qdd, 1e-10)) << entry.first << " solver " << solver;
      if (solver == LinearSolverPartialPivLU) {
        // The kept LU is the KKT matrix's: it reproduces A and the solution [qdd; -lambda].
        ASSERT_EQ(s.cs.A_lu.rows(), s.cs.A.rows()) << entry.first;
        EXPECT_TRUE(Near(MatrixNd(s.cs.A_lu.reconstructedMatrix()), s.cs.A, 1e-12)) << entry.first;
        EXPECT_TRUE(Near(VectorNd(s.cs.A_lu.solve(s.cs.b)), s.cs.x, 1e-10)) << entry.first;
      }
    }
    s.cs.SetSolver(LinearSolverColPivHouseholderQR);
    // The Data form on a shared const Model gives the same result.
    Data data(s.model);
    ConstraintSet cs_copy = s.cs.Copy();
    cs_copy.Bind(s.model);
    VectorNd qdd_data(n);
    const Model& shared = s.model;
    ForwardDynamicsConstraintsDirect(shared, data, s.q, s.qd, s.tau, cs_copy, qdd_data);
    EXPECT_TRUE(Near(qdd_direct, qdd_data, 1e-14)) << entry.first;
  }
}

/// RK4 of the constrained dynamics for `seconds`; returns the largest
/// position-constraint error seen.
double integrate(System& s, double seconds, double h) {
  const unsigned int n = s.model.qdot_size;
  VectorNd err(s.cs.size());
  double max_err = 0.;
  auto acc = [&](const VectorNd& q, const VectorNd& qd) {
    VectorNd qdd(n);
    ForwardDynamicsConstraintsDirect(s.model, q, qd, s.tau, s.cs, qdd);
    return qdd;
  };
  for (int step = 0; step < static_cast<int>(seconds / h + 0.5); ++step) {
    const VectorNd k1q = s.qd, k1v = acc(s.q, s.qd);
    const VectorNd k2q = s.qd + 0.5 * h * k1v, k2v = acc(s.q + 0.5 * h * k1q, k2q);
    const VectorNd k3q = s.qd + 0.5 * h * k2v, k3v = acc(s.q + 0.5 * h * k2q, k3q);
    const VectorNd k4q = s.qd + h * k3v, k4v = acc(s.q + h * k3q, k4q);
    s.q += h / 6. * (k1q + 2. * k2q + 2. * k3q + k4q);
    s.qd += h / 6. * (k1v + 2. * k2v + 2. * k3v + k4v);
    CalcConstraintsPositionError(s.model, s.q, s.cs, err);
    max_err = std::max(max_err, maxAbs(err));
  }
  return max_err;
}

// With consistent initial conditions and Baumgarte stabilisation, 10 s of
// RK4 (h = 1 ms) keep the loop-closure position error below 1e-8 m.
// RBDL's four-bar programs close the loop with spatial axes that the planar
// linkage never violates: zero rows of G, a rank-deficient Jacobian. RBDL
// solves it with the set's ColPivHouseholderQR, and so does the null-space
// method: the same motion and generalized constraint force as the two-row loop.
TEST(ConstrainedDynamics, NullSpaceSolvesRedundantLoopsAsRbdl) {
  System s = fourBar(false);
  const unsigned int rocker = s.model.GetBodyId("rocker");
  const SpatialTransform ground = Xtrans(Vector3d(2., 0., 0.)), tip = Xtrans(Vector3d(1.5, 0., 0.));
  VectorNd expected(3);
  ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, s.tau, s.cs, expected);
  const VectorNd expected_force = s.cs.G.transpose() * s.cs.force;
  // Three rows (one of them zero) and five rows (more rows than dofs).
  for (const std::vector<SpatialVector>& axes :
       {std::vector<SpatialVector>{kTx, kTy, kTz},
        std::vector<SpatialVector>{kTx, kRx, kTy, kRy, kTz}}) {
    ConstraintSet redundant;
    for (const SpatialVector& axis : axes)
      redundant.AddLoopConstraint(0, rocker, ground, tip, axis, false, 0.05, "close");
    redundant.Bind(s.model);
    VectorNd qdd(3);
    ForwardDynamicsConstraintsNullSpace(s.model, s.q, s.qd, s.tau, redundant, qdd);
    EXPECT_TRUE(Near(qdd, expected, 1e-9)) << axes.size() << " rows";
    EXPECT_TRUE(Near(redundant.G.transpose() * redundant.force, expected_force, 1e-8))
        << axes.size() << " rows";
    ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, s.tau, redundant, qdd);
    EXPECT_TRUE(Near(qdd, expected, 1e-9)) << axes.size() << " rows";
    // The solvers that need a regular matrix still refuse it.
    redundant.SetSolver(LinearSolverPartialPivLU);
    EXPECT_THROW(ForwardDynamicsConstraintsNullSpace(s.model, s.q, s.qd, s.tau, redundant, qdd),
                 Errors::RBDLInvalidParameterError);
  }
}

TEST(ConstrainedDynamics, LinkagesStayClosedOverTenSeconds) {
  for (bool four_bar : {true, false}) {
    System s = four_bar ? fourBar(true) : sliderCrank(true);
    VectorNd err(s.cs.size());
    CalcConstraintsPositionError(s.model, s.q, s.cs, err);
    ASSERT_LT(maxAbs(err), 1e-12);
    const double max_err = integrate(s, 10.0, 1e-3);
    EXPECT_LT(max_err, 1e-8) << (four_bar ? "four-bar" : "slider-crank");
    // The linkage really moved.
    EXPECT_GT(s.qd.norm(), 1e-3);
  }
}

TEST(ConstrainedPhysics, BoxOnThreeContactsCarriesItsWeight) {
  System s;
  s.model.gravity = Vector3d(0., 0., -9.81);
  const double m = 4.0;
  const Vector3d com(0.05, -0.1, 0.3);
  const unsigned int box = s.model.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase),
                                           Body(m, com, Vector3d(0.1, 0.1, 0.1)), "box");
  const std::vector<Vector3d> points = {Vector3d(0.5, 0., 0.), Vector3d(-0.3, 0.4, 0.),
                                        Vector3d(-0.3, -0.4, 0.)};
  for (const Vector3d& p : points)
    s.cs.AddContactConstraint(box, p, Vector3d(0., 0., 1.));
  s.cs.AddContactConstraint(box, points[0], Vector3d(1., 0., 0.));
  s.cs.AddContactConstraint(box, points[0], Vector3d(0., 1., 0.));
  s.cs.AddContactConstraint(box, points[1], Vector3d(1., 0., 0.));
  s.cs.Bind(s.model);
  VectorNd q = VectorNd::Zero(7), qd = VectorNd::Zero(6), tau = VectorNd::Zero(6), qdd(6);
  q[6] = 1.;
  ForwardDynamicsConstraintsDirect(s.model, q, qd, tau, s.cs, qdd);
  EXPECT_LT(qdd.norm(), 1e-12);
  const double f0 = s.cs.force[0], f1 = s.cs.force[1], f2 = s.cs.force[2];
  EXPECT_NEAR(f0 + f1 + f2, m * 9.81, 1e-10);
  // Centre of pressure = ground projection of the centre of mass.
  const Vector3d cop = (f0 * points[0] + f1 * points[1] + f2 * points[2]) / (f0 + f1 + f2);
  EXPECT_NEAR(cop[0], com[0], 1e-12);
  EXPECT_NEAR(cop[1], com[1], 1e-12);
  // Reported forces: +lambda n on the body at the point, opposite on the ground.
  std::vector<unsigned int> ids;
  std::vector<SpatialTransform> frames;
  std::vector<SpatialVector> forces;
  s.cs.calcForces(s.cs.getGroupIndexByAssignedId(0), s.model, q, qd, ids, frames, forces, true);
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_NEAR(forces[0][5], f0, 1e-12);
  EXPECT_NEAR(forces[1][5], -f0, 1e-12);
  EXPECT_TRUE(Near(points[0], frames[0].r, 1e-12));
}

TEST(ConstrainedPhysics, StandingHumanInStaticEquilibrium) {
  System s = standingHuman();
  std::vector<bool> actuated(12, true);
  actuated[0] = actuated[1] = actuated[2] = false;  // the pelvis is free
  s.cs.SetActuationMap(s.model, actuated);
  EXPECT_TRUE(isConstrainedSystemFullyActuated(s.model, s.q, s.qd, s.cs));
  {
    // The actuation map survives Copy() and Bind (the per-thread workflow).
    ConstraintSet copy = s.cs.Copy();
    copy.Bind(s.model);
    VectorNd qdd_copy(12), tau_copy(12);
    InverseDynamicsConstraints(s.model, s.q, s.qd, VectorNd::Zero(12), copy, qdd_copy, tau_copy);
    EXPECT_GT(tau_copy.norm(), 1.);
  }
  VectorNd qdd_out(12), tau(12);
  InverseDynamicsConstraints(s.model, s.q, s.qd, VectorNd::Zero(12), s.cs, qdd_out, tau);
  EXPECT_LT(qdd_out.norm(), 1e-10);
  EXPECT_LT(tau.head(3).norm(), 1e-10);
  const VectorNd lambda_id = s.cs.force;
  // The static torques hold the human still under the contact forces.
  VectorNd qdd(12);
  ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, tau, s.cs, qdd);
  EXPECT_LT(qdd.norm(), 1e-10);
  EXPECT_TRUE(Near(lambda_id, s.cs.force, 1e-10));
  // Vertical contact forces carry the 80 kg body.
  EXPECT_NEAR(s.cs.force[1] + s.cs.force[2], 80. * 9.81, 1e-8);
  // Inverse dynamics with constraints for a moving desired acceleration.
  std::mt19937 rng(2);
  const VectorNd qd = randomVector(12, rng, 0.5);
  // Constraint-consistent velocity and acceleration: project onto G qd = 0.
  VectorNd qd_ok(12);
  CalcAssemblyQDot(s.model, s.q, qd, s.cs, qd_ok, VectorNd::Ones(12));
  const VectorNd qdd_desired = randomVector(12, rng);
  InverseDynamicsConstraints(s.model, s.q, qd_ok, qdd_desired, s.cs, qdd_out, tau);
  EXPECT_TRUE(Near(VectorNd(qdd_desired.tail(9)), VectorNd(qdd_out.tail(9)), 1e-10));
  ForwardDynamicsConstraintsDirect(s.model, s.q, qd_ok, tau, s.cs, qdd);
  EXPECT_TRUE(Near(qdd_out, qdd, 1e-9));
  // The relaxed form gives torques whose forward dynamics reproduce its accelerations.
  VectorNd qdd_relaxed(12), tau_relaxed(12);
  InverseDynamicsConstraintsRelaxed(s.model, s.q, qd_ok, qdd_desired, s.cs, qdd_relaxed,
                                    tau_relaxed);
  EXPECT_LT(tau_relaxed.head(3).norm(), 1e-8);
  ForwardDynamicsConstraintsDirect(s.model, s.q, qd_ok, tau_relaxed, s.cs, qdd);
  EXPECT_TRUE(Near(qdd_relaxed, qdd, 1e-8));
}

// A free body welded to the tip of a pendulum by a 6-row loop constraint
// moves like the same body attached to the tip by a fixed joint.
TEST(LoopConstraints, WeldEqualsTree) {
  std::mt19937 rng(4);
  const Body link = randomBody(rng), load = randomBody(rng);
  const SpatialTransform tip = randomTransform(rng);
  Model tree;
  unsigned int a = tree.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), link, "a");
  unsigned int b =
      tree.AddBody(a, Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeRevoluteY), link, "b");
  tree.AddBody(b, tip, Joint(JointTypeFixed), load, "load");

  Model loop;
  a = loop.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), link, "a");
  b = loop.AddBody(a, Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeRevoluteY), link, "b");
  const unsigned int free_body =
      loop.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), load, "load");
  ConstraintSet cs;
  // Frame on b at the load's origin, rotated like the load (RBDL: E rotates frame into body
  // coordinates).
  const SpatialTransform on_b(tip.E.transpose(), tip.r);
  for (const SpatialVector& axis : {kRx, kRy, kRz, kTx, kTy, kTz})
    cs.AddLoopConstraint(b, free_body, on_b, SpatialTransform(), axis, false, 0.1, "weld");
  cs.Bind(loop);
  EXPECT_EQ(cs.constraints.size(), 1u);  // one group of six rows
  const VectorNd q_tree = randomVector(2, rng), qd_tree = randomVector(2, rng),
                 tau_tree = randomVector(2, rng);
  // The free body's state from the tree's kinematics.
  VectorNd q(loop.q_size), qd(loop.qdot_size), tau = VectorNd::Zero(loop.qdot_size);
  q.head(2) = q_tree;
  const unsigned int load_id = tree.GetBodyId("load");
  const Vector3d origin = CalcBodyToBaseCoordinates(tree, q_tree, load_id, Vector3d::Zero());
  const Matrix3d E = CalcBodyWorldOrientation(tree, q_tree, load_id);
  q.segment<3>(2) = origin;
  loop.SetQuaternion(free_body, Quaternion::fromMatrix(E), q);
  const SpatialVector v = CalcPointVelocity6D(tree, q_tree, qd_tree, load_id, Vector3d::Zero());
  qd.head(2) = qd_tree;
  qd.segment<3>(2) = v.tail<3>();
  qd.segment<3>(5) = E * v.head<3>();  // spherical qdot: body-frame angular velocity
  tau.head(2) = tau_tree;
  VectorNd err(6), verr(6);
  CalcConstraintsPositionError(loop, q, cs, err);
  EXPECT_LT(maxAbs(err), 1e-12);
  CalcConstraintsVelocityError(loop, q, qd, cs, verr);
  EXPECT_LT(maxAbs(verr), 1e-12);
  VectorNd qdd_tree(2), qdd_loop(loop.qdot_size);
  ForwardDynamics(tree, q_tree, qd_tree, tau_tree, qdd_tree);
  ForwardDynamicsConstraintsDirect(loop, q, qd, tau, cs, qdd_loop);
  EXPECT_TRUE(Near(qdd_tree, VectorNd(qdd_loop.head(2)), 1e-10));
  ForwardDynamicsConstraintsNullSpace(loop, q, qd, tau, cs, qdd_loop);
  EXPECT_TRUE(Near(qdd_tree, VectorNd(qdd_loop.head(2)), 1e-10));
}

/// RBDL's Model& interface only: a point contact along one world normal.
class CustomPointContact : public Constraint {
 public:
  CustomPointContact(unsigned int body, const Vector3d& point, const Vector3d& normal)
      : Constraint("custom contact", ConstraintTypeCustom, 1, 7), normal_(normal) {
    bodyIds = {body, 0};
    bodyFrames = {SpatialTransform(Matrix3d::Identity(), point), SpatialTransform()};
  }
  void bind(const Model& model) override { G_ = MatrixNd::Zero(3, model.qdot_size); }
  void calcConstraintJacobian(Model& model, const double, const VectorNd& Q, const VectorNd&,
                              MatrixNd& GSys, ConstraintCache&, bool update) override {
    G_.setZero();
    CalcPointJacobian(model, Q, bodyIds[0], bodyFrames[0].r, G_, update);
    GSys.row(rowInSystem) = normal_.transpose() * G_;
  }
  void calcGamma(Model& model, const double, const VectorNd& Q, const VectorNd& QDot,
                 const MatrixNd&, VectorNd& gammaSys, ConstraintCache& cache,
                 bool update) override {
    gammaSys[rowInSystem] = -normal_.dot(CalcPointAcceleration(
        model, Q, QDot, cache.vecNZeros, bodyIds[0], bodyFrames[0].r, update));
  }
  void calcPositionError(Model&, const double, const VectorNd&, VectorNd& err, ConstraintCache&,
                         bool) override {
    err[rowInSystem] = 0.;
  }
  void calcVelocityError(Model& model, const double, const VectorNd& Q, const VectorNd& QDot,
                         const MatrixNd&, VectorNd& derr, ConstraintCache&, bool update) override {
    derr[rowInSystem] =
        normal_.dot(CalcPointVelocity(model, Q, QDot, bodyIds[0], bodyFrames[0].r, update));
  }
  void calcConstraintForces(Model&, const double, const VectorNd&, const VectorNd&, const MatrixNd&,
                            const VectorNd& lambda, std::vector<unsigned int>& bodies,
                            std::vector<SpatialTransform>& frames,
                            std::vector<SpatialVector>& forces, ConstraintCache&, bool,
                            bool) override {
    bodies = bodyIds;
    frames = bodyFrames;
    const Vector3d f = normal_ * lambda[rowInSystem];
    forces = {SpatialVector(0, 0, 0, f[0], f[1], f[2]),
              SpatialVector(0, 0, 0, -f[0], -f[1], -f[2])};
  }

 private:
  Vector3d normal_;
  MatrixNd G_;
};

TEST(CustomConstraints, EqualTheBuiltInConstraintTheyReimplement) {
  System built_in = boxOnThreeContacts();
  Model model = built_in.model;
  ConstraintSet custom;
  const unsigned int box = model.GetBodyId("box");
  custom.AddContactConstraint(box, Vector3d(0.5, 0.0, 0.), Vector3d(0., 0., 1.), "front");
  custom.AddCustomConstraint(
      std::make_shared<CustomPointContact>(box, Vector3d(-0.3, 0.4, 0.), Vector3d(0., 0., 1.)));
  custom.AddContactConstraint(box, Vector3d(-0.3, -0.4, 0.), Vector3d(0., 0., 1.), "right");
  custom.Bind(model);
  EXPECT_EQ(custom.getGroupIndexByName("custom contact"), 1u);
  EXPECT_EQ(custom.getGroupIndexById(7), 1u);
  VectorNd qdd_a(model.qdot_size), qdd_b(model.qdot_size);
  ForwardDynamicsConstraintsDirect(built_in.model, built_in.q, built_in.qd, built_in.tau,
                                   built_in.cs, qdd_a);
  ForwardDynamicsConstraintsDirect(model, built_in.q, built_in.qd, built_in.tau, custom, qdd_b);
  EXPECT_TRUE(Near(qdd_a, qdd_b, 1e-12));
  EXPECT_TRUE(Near(built_in.cs.force, custom.force, 1e-10));
  // RBDL-only custom constraints refuse a separate Data with a clear error.
  Data data(model);
  VectorNd out(model.qdot_size);
  EXPECT_THROW(ForwardDynamicsConstraintsDirect(model, data, built_in.q, built_in.qd, built_in.tau,
                                                custom, out),
               Errors::RBDLMissingImplementationError);
  // Without calcDerivativesData their derivatives are unknown: a clear error naming them.
  ConstraintDerivatives derivatives;
  EXPECT_ERROR(CalcConstraintsDerivatives(model, data, built_in.q, built_in.qd, qdd_b, custom.force,
                                          custom, derivatives),
               Errors::RBDLMissingImplementationError, "custom contact", "calcDerivativesData");
}

TEST(Impulses, PostImpactVelocitiesSatisfyTheConstraintsAndLoseEnergy) {
  System s = boxOnThreeContacts();
  std::mt19937 rng(8);
  const VectorNd qd_minus = randomVector(s.model.qdot_size, rng, 2.0);
  VectorNd qd_direct(s.model.qdot_size), qd_range(s.model.qdot_size), qd_null(s.model.qdot_size);
  ComputeConstraintImpulsesDirect(s.model, s.q, qd_minus, s.cs, qd_direct);
  const VectorNd impulse = s.cs.impulse;
  EXPECT_LT((s.cs.G * qd_direct - s.cs.v_plus).norm(), 1e-12);
  EXPECT_LE(Utils::CalcKineticEnergy(s.model, s.q, qd_direct),
            Utils::CalcKineticEnergy(s.model, s.q, qd_minus) + 1e-12);
  ComputeConstraintImpulsesRangeSpaceSparse(s.model, s.q, qd_minus, s.cs, qd_range);
  EXPECT_TRUE(Near(qd_direct, qd_range, 1e-10));
  EXPECT_TRUE(Near(impulse, s.cs.impulse, 1e-10));
  ComputeConstraintImpulsesNullSpace(s.model, s.q, qd_minus, s.cs, qd_null);
  EXPECT_TRUE(Near(qd_direct, qd_null, 1e-10));
  EXPECT_TRUE(Near(impulse, s.cs.impulse, 1e-10));
  // A non-zero desired separation velocity.
  s.cs.v_plus.setConstant(0.1);
  ComputeConstraintImpulsesDirect(s.model, s.q, qd_minus, s.cs, qd_direct);
  EXPECT_LT((s.cs.G * qd_direct - s.cs.v_plus).norm(), 1e-12);
}

TEST(Assembly, ConvergesFromAPerturbedState) {
  System s = fourBar(false);
  VectorNd perturbed = s.q;
  perturbed[0] += 0.05;
  perturbed[2] -= 0.1;
  VectorNd q(3), err(2);
  ASSERT_TRUE(CalcAssemblyQ(s.model, perturbed, s.cs, q, VectorNd::Ones(3)));
  CalcConstraintsPositionError(s.model, q, s.cs, err);
  EXPECT_LT(maxAbs(err), 1e-12);
  VectorNd qd(3);
  VectorNd qd0(3);
  qd0 << 0.3, -0.2, 0.5;
  CalcAssemblyQDot(s.model, q, qd0, s.cs, qd, VectorNd::Ones(3));
  MatrixNd G = MatrixNd::Zero(2, 3);
  CalcConstraintsJacobian(s.model, q, s.cs, G);
  EXPECT_LT((G * qd).norm(), 1e-12);
  // A floating base with quaternions: the welded load snaps back onto the pendulum.
  std::mt19937 rng(6);
  Model loop;
  const unsigned int a =
      loop.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), randomBody(rng), "a");
  const unsigned int free_body =
      loop.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), randomBody(rng), "load");
  ConstraintSet cs;
  for (const SpatialVector& axis : {kRx, kRy, kRz, kTx, kTy, kTz})
    cs.AddLoopConstraint(a, free_body, Xtrans(Vector3d(1., 0., 0.)), SpatialTransform(), axis);
  cs.Bind(loop);
  VectorNd q0 = VectorNd::Zero(loop.q_size);
  q0[0] = 0.4;
  q0.segment<3>(1) = Vector3d(0.9, 0.5, 0.1);
  loop.SetQuaternion(free_body, Quaternion::fromAxisAngle(Vector3d(0.2, 0.3, 1.).normalized(), 0.5),
                     q0);
  VectorNd weights = VectorNd::Ones(loop.qdot_size);
  weights[0] = 100.;  // keep the pendulum, move the load
  VectorNd q_out(loop.q_size), e(6);
  ASSERT_TRUE(CalcAssemblyQ(loop, q0, cs, q_out, weights));
  CalcConstraintsPositionError(loop, q_out, cs, e);
  EXPECT_LT(maxAbs(e), 1e-12);
}

TEST(Threads, ConstraintSetCopiesWithDataPerThread) {
  System s = standingHuman();
  const Model& model = s.model;
  std::mt19937 rng(1);
  std::vector<VectorNd> taus;
  for (int k = 0; k < 50; ++k)
    taus.push_back(randomVector(12, rng, 50.));
  auto run = [&](std::vector<VectorNd>& out) {
    ConstraintSet cs = s.cs.Copy();
    cs.Bind(model);
    Data data(model);
    for (const VectorNd& tau : taus) {
      VectorNd qdd(12);
      ForwardDynamicsConstraintsRangeSpaceSparse(model, data, s.q, s.qd, tau, cs, qdd);
      out.push_back(qdd);
    }
  };
  std::vector<VectorNd> serial, a, b;
  run(serial);
  std::thread ta([&] { run(a); }), tb([&] { run(b); });
  ta.join();
  tb.join();
  for (size_t k = 0; k < taus.size(); ++k) {
    EXPECT_TRUE(Near(serial[k], a[k], 1e-14));
    EXPECT_TRUE(Near(serial[k], b[k], 1e-14));
  }
}

TEST(ConstraintErrors, BadInputIsNamed) {
  System s = boxOnThreeContacts();
  const auto message = sinew_test::errorMessage;
  // Unknown body and zero normal.
  ConstraintSet unknown;
  unknown.AddContactConstraint(999, Vector3d::Zero(), Vector3d(0., 0., 1.), "ghost");
  EXPECT_NE(message([&] { unknown.Bind(s.model); }).find("'ghost'"), std::string::npos);
  ConstraintSet zero_normal;
  EXPECT_NE(message([&] {
              zero_normal.AddContactConstraint(1, Vector3d::Zero(), Vector3d::Zero(), "flat");
            }).find("unit vector"),
            std::string::npos);
  // Used before Bind, or after the model changed.
  ConstraintSet unbound;
  unbound.AddContactConstraint(s.model.GetBodyId("box"), Vector3d::Zero(), Vector3d(0., 0., 1.));
  VectorNd qdd(s.model.qdot_size);
  EXPECT_NE(message([&] {
              ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, s.tau, unbound, qdd);
            }).find("before Bind"),
            std::string::npos);
  Model grown = s.model;
  grown.AppendBody(SpatialTransform(), Joint(JointTypeRevoluteX),
                   Body(1., Vector3d::Zero(), Vector3d::Ones()));
  VectorNd q_grown = VectorNd::Zero(grown.q_size), v_grown = VectorNd::Zero(grown.qdot_size),
           out(grown.qdot_size);
  q_grown[grown.multdof3_w_index[grown.GetBodyId("box")]] = 1.;
  EXPECT_NE(message([&] {
              ForwardDynamicsConstraintsDirect(grown, q_grown, v_grown, v_grown, s.cs, out);
            }).find("model changed"),
            std::string::npos);
  EXPECT_NE(message([&] {
              s.cs.AddContactConstraint(1, Vector3d::Zero(), Vector3d(0., 0., 1.));
            }).find("already bound"),
            std::string::npos);
  // Two identical contacts: a rank-deficient Jacobian, named by its row.
  ConstraintSet twice;
  const unsigned int box = s.model.GetBodyId("box");
  twice.AddContactConstraint(box, Vector3d(0.5, 0., 0.), Vector3d(0., 0., 1.), "first");
  twice.AddContactConstraint(box, Vector3d(-0.3, 0.4, 0.), Vector3d(0., 0., 1.), "second");
  twice.AddContactConstraint(box, Vector3d(0.5, 0., 0.), Vector3d(0., 0., 1.), "again");
  twice.Bind(s.model);
  twice.SetSolver(LinearSolverPartialPivLU);
  typedef void (*Solver)(Model&, const VectorNd&, const VectorNd&, const VectorNd&, ConstraintSet&,
                         VectorNd&, bool, std::vector<SpatialVector>*);
  for (Solver solve : std::vector<Solver>{ForwardDynamicsConstraintsDirect,
                                          ForwardDynamicsConstraintsRangeSpaceSparse,
                                          ForwardDynamicsConstraintsNullSpace}) {
    const std::string m =
        message([&] { solve(s.model, s.q, s.qd, s.tau, twice, qdd, true, NULL); });
    EXPECT_NE(m.find("rank deficient"), std::string::npos) << m;
    EXPECT_NE(m.find("'again'"), std::string::npos) << m;
  }
  EXPECT_NE(message([&] {
              ForwardDynamicsContactsKokkevis(s.model, s.q, s.qd, s.tau, twice, qdd);
            }).find("rank deficient"),
            std::string::npos);
  // Kokkevis refuses loops.
  System linkage = fourBar(false);
  VectorNd qdd3(3);
  EXPECT_NE(message([&] {
              ForwardDynamicsContactsKokkevis(linkage.model, linkage.q, linkage.qd, linkage.tau,
                                              linkage.cs, qdd3);
            }).find("contact constraints only"),
            std::string::npos);
  // Assembly that cannot converge: the rocker cannot reach a point 10 m away.
  ConstraintSet far;
  far.AddLoopConstraint(0, linkage.model.GetBodyId("rocker"), Xtrans(Vector3d(10., 0., 0.)),
                        Xtrans(Vector3d(1.5, 0., 0.)), kTx);
  far.AddLoopConstraint(0, linkage.model.GetBodyId("rocker"), Xtrans(Vector3d(10., 0., 0.)),
                        Xtrans(Vector3d(1.5, 0., 0.)), kTy);
  far.Bind(linkage.model);
  VectorNd q_far(3);
  EXPECT_FALSE(CalcAssemblyQ(linkage.model, linkage.q, far, q_far, VectorNd::Ones(3), 1e-12, 30));
  EXPECT_TRUE(q_far.allFinite());
  // Wrong sizes and non-finite state.
  VectorNd short_q(3);
  EXPECT_NE(message([&] {
              ForwardDynamicsConstraintsDirect(s.model, short_q, s.qd, s.tau, s.cs, qdd);
            }).find("expected"),
            std::string::npos);
  VectorNd bad_tau = s.tau;
  bad_tau[0] = std::nan("");
  EXPECT_NE(message([&] {
              ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, bad_tau, s.cs, qdd);
            }).find("Tau[0]"),
            std::string::npos);
  EXPECT_NE(message([&] {
              InverseDynamicsConstraints(s.model, s.q, s.qd, s.qd, s.cs, qdd, qdd);
            }).find("SetActuationMap"),
            std::string::npos);
  EXPECT_NE(message([&] { s.cs.getGroupIndexByName("nope"); }).find("nope"), std::string::npos);
  // A copy shares the constraint objects; extending a shared group gives the
  // extending set its own copy of the group and leaves the other set as it was.
  ConstraintSet original;
  original.AddContactConstraint(box, Vector3d(0.5, 0., 0.), Vector3d(0., 0., 1.));
  const ConstraintSet& source = original;
  ConstraintSet copy = source.Copy();
  EXPECT_EQ(copy.contactConstraints[0], original.contactConstraints[0]);
  copy.AddContactConstraint(box, Vector3d(0.5, 0., 0.), Vector3d(1., 0., 0.));
  EXPECT_EQ(copy.size(), 2u);
  EXPECT_EQ(copy.contactConstraints.size(), 1u);
  EXPECT_EQ(copy.contactConstraints[0]->getConstraintSize(), 2u);
  EXPECT_EQ(original.size(), 1u);
  EXPECT_EQ(original.contactConstraints[0]->getConstraintSize(), 1u);
  original.AddContactConstraint(box, Vector3d(0.5, 0., 0.), Vector3d(0., 1., 0.));
  EXPECT_EQ(original.contactConstraints[0]->getConstraintSize(), 2u);
  EXPECT_EQ(copy.contactConstraints[0]->getConstraintSize(), 2u);
  EXPECT_NE(copy.contactConstraints[0], original.contactConstraints[0]);
  ASSERT_TRUE(copy.Bind(s.model) && original.Bind(s.model));
  MatrixNd G_copy, G_original;
  CalcConstraintsJacobian(s.model, s.q, copy, G_copy);
  CalcConstraintsJacobian(s.model, s.q, original, G_original);
  EXPECT_EQ(G_copy.row(0), G_original.row(0));
  EXPECT_NE(G_copy.row(1), G_original.row(1));
  // Redundant rows (three points held in three directions): the default
  // ColPivHouseholderQR solves them as RBDL does, the same motion as the
  // direct method; a solver that needs a regular matrix reports them.
  ConstraintSet too_many;
  for (const Vector3d& p :
       {Vector3d(0.5, 0., 0.), Vector3d(-0.3, 0.4, 0.), Vector3d(-0.3, -0.4, 0.)})
    for (const Vector3d& n : {Vector3d(1., 0., 0.), Vector3d(0., 1., 0.), Vector3d(0., 0., 1.)})
      too_many.AddContactConstraint(box, p, n);
  too_many.Bind(s.model);
  VectorNd qdd_direct(qdd.size());
  ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, s.tau, too_many, qdd_direct);
  ForwardDynamicsConstraintsNullSpace(s.model, s.q, s.qd, s.tau, too_many, qdd);
  EXPECT_TRUE(Near(qdd, qdd_direct, 1e-8));
  too_many.SetSolver(LinearSolverPartialPivLU);
  EXPECT_NE(message([&] {
              ForwardDynamicsConstraintsNullSpace(s.model, s.q, s.qd, s.tau, too_many, qdd);
            }).find("rank deficient"),
            std::string::npos);
  // LLT cannot factor the indefinite KKT system.
  twice.SetSolver(LinearSolverLLT);
  EXPECT_NE(message([&] {
              ForwardDynamicsConstraintsDirect(s.model, s.q, s.qd, s.tau, twice, qdd);
            }).find("indefinite"),
            std::string::npos);
}

}  // namespace
