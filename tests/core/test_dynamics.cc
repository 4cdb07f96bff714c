// Dynamics identities on seeded random trees of every joint type, plus
// hand-computed pendulums, emulated vs native joints and merged fixed bodies.
#include "test_helpers.h"

using namespace sinew_test;

namespace {

const double kTol = 1e-10;

class RandomTrees : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    static const std::vector<std::pair<std::string, Model> > models = testModels();
    model_ = models[GetParam()].second;
    name_ = models[GetParam()].first;
    rng_.seed(1000 + GetParam());
    q_ = randomQ(model_, rng_);
    qd_ = randomVector(model_.qdot_size, rng_);
    qdd_ = randomVector(model_.qdot_size, rng_);
    tau_ = randomVector(model_.qdot_size, rng_, 10.0);
  }
  MatrixNd massMatrix() {
    MatrixNd H = MatrixNd::Zero(model_.qdot_size, model_.qdot_size);
    CompositeRigidBodyAlgorithm(model_, q_, H);
    return H;
  }
  Model model_;
  std::string name_;
  std::mt19937 rng_;
  VectorNd q_, qd_, qdd_, tau_;
};

TEST_P(RandomTrees, ForwardDynamicsInvertsInverseDynamics) {
  VectorNd tau(model_.qdot_size), qdd(model_.qdot_size);
  InverseDynamics(model_, q_, qd_, qdd_, tau);
  ForwardDynamics(model_, q_, qd_, tau, qdd);
  EXPECT_TRUE(Near(qdd_, qdd, kTol)) << name_;
}

TEST_P(RandomTrees, CrbaColumnsEqualRneaDifferences) {
  const MatrixNd H = massMatrix();
  const VectorNd zero = VectorNd::Zero(model_.qdot_size);
  VectorNd tau0(model_.qdot_size), tau_k(model_.qdot_size);
  InverseDynamics(model_, q_, zero, zero, tau0);
  for (unsigned int k = 0; k < model_.qdot_size; ++k) {
    VectorNd e = zero;
    e[k] = 1.0;
    InverseDynamics(model_, q_, zero, e, tau_k);
    EXPECT_TRUE(Near(VectorNd(H.col(k)), VectorNd(tau_k - tau0), kTol)) << name_ << " column " << k;
  }
}

TEST_P(RandomTrees, MassMatrixIsSymmetricPositiveDefinite) {
  const MatrixNd H = massMatrix();
  EXPECT_LE((H - H.transpose()).norm(), kTol * H.norm()) << name_;
  const Eigen::SelfAdjointEigenSolver<MatrixNd> eig(H);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << name_;
}

TEST_P(RandomTrees, NonlinearEffectsEqualRneaWithZeroAcceleration) {
  VectorNd c(model_.qdot_size), tau(model_.qdot_size);
  NonlinearEffects(model_, q_, qd_, c);
  InverseDynamics(model_, q_, qd_, VectorNd::Zero(model_.qdot_size), tau);
  EXPECT_TRUE(Near(tau, c, kTol)) << name_;
}

TEST_P(RandomTrees, MInvTimesTauSolvesWithMassMatrix) {
  const MatrixNd H = massMatrix();
  VectorNd qdd(model_.qdot_size);
  CalcMInvTimesTau(model_, q_, tau_, qdd);
  EXPECT_TRUE(Near(VectorNd(H.llt().solve(tau_)), qdd, kTol)) << name_;
  // Without the kinematics update it reuses X_lambda from the last update.
  VectorNd qdd2(model_.qdot_size);
  CalcMInvTimesTau(model_, q_, tau_, qdd2, false);
  EXPECT_TRUE(Near(qdd, qdd2, kTol)) << name_;
}

TEST_P(RandomTrees, LagrangianForwardDynamicsEqualsAbaForEverySolver) {
  VectorNd qdd_aba(model_.qdot_size);
  ForwardDynamics(model_, q_, qd_, tau_, qdd_aba);
  for (LinearSolver solver : {LinearSolverPartialPivLU, LinearSolverColPivHouseholderQR,
                              LinearSolverHouseholderQR, LinearSolverLLT}) {
    VectorNd qdd(model_.qdot_size), C(model_.qdot_size);
    MatrixNd H(model_.qdot_size, model_.qdot_size);
    ForwardDynamicsLagrangian(model_, q_, qd_, tau_, qdd, solver, NULL, &H, &C);
    EXPECT_TRUE(Near(qdd_aba, qdd, kTol)) << name_ << " solver " << solver;
    EXPECT_TRUE(Near(VectorNd(H * qdd + C), tau_, kTol)) << name_;
  }
}

TEST_P(RandomTrees, ExternalForcesEqualJacobianTransposeTorques) {
  std::vector<SpatialVector> f_ext(model_.mBodies.size(), SpatialVector::Zero());
  VectorNd expected = VectorNd::Zero(model_.qdot_size);
  for (unsigned int i = 1; i < model_.mBodies.size(); ++i) {
    f_ext[i] = SpatialVector(randomVector(6, rng_, 5.0));
    // Jacobian of the body-fixed point at the base origin: [w; v_O] in base coordinates.
    const Vector3d origin_in_body = CalcBaseToBodyCoordinates(model_, q_, i, Vector3d::Zero());
    MatrixNd J = MatrixNd::Zero(6, model_.qdot_size);
    CalcPointJacobian6D(model_, q_, i, origin_in_body, J);
    expected -= J.transpose() * f_ext[i];
  }
  VectorNd tau(model_.qdot_size), tau_f(model_.qdot_size);
  InverseDynamics(model_, q_, qd_, qdd_, tau);
  InverseDynamics(model_, q_, qd_, qdd_, tau_f, &f_ext);
  EXPECT_TRUE(Near(expected, VectorNd(tau_f - tau), kTol)) << name_;
  // ABA with the same forces inverts RNEA with them.
  VectorNd qdd(model_.qdot_size);
  ForwardDynamics(model_, q_, qd_, tau_f, qdd, &f_ext);
  EXPECT_TRUE(Near(qdd_, qdd, kTol)) << name_;
  // NonlinearEffects with forces.
  VectorNd c(model_.qdot_size), c_f(model_.qdot_size);
  NonlinearEffects(model_, q_, qd_, c);
  NonlinearEffects(model_, q_, qd_, c_f, &f_ext);
  EXPECT_TRUE(Near(expected, VectorNd(c_f - c), kTol)) << name_;
}

TEST_P(RandomTrees, DataFormEqualsModelForm) {
  Data data(model_);
  VectorNd qdd_a(model_.qdot_size), qdd_b(model_.qdot_size);
  ForwardDynamics(model_, q_, qd_, tau_, qdd_a);
  const Model& const_model = model_;
  ForwardDynamics(const_model, data, q_, qd_, tau_, qdd_b);
  EXPECT_TRUE(Near(qdd_a, qdd_b, 1e-14)) << name_;
}

INSTANTIATE_TEST_SUITE_P(Core, RandomTrees, ::testing::Range(0, 12));

// A free-floating tree without gravity conserves energy; classical RK4 with
// h = 1 ms over 1 s keeps the relative drift below 1e-8.
TEST(EnergyConservation, FreeFloatingTreeUnderRK4) {
  TreeOptions options;
  options.floating_base = true;
  options.bodies = 5;
  options.kinds = {JointKind::RevoluteX, JointKind::Revolute,  JointKind::Spherical,
                   JointKind::EulerZYX,  JointKind::Prismatic, JointKind::Fixed};
  Model model = randomTree(7, options);
  model.gravity.setZero();
  std::mt19937 rng(3);
  VectorNd q = randomQ(model, rng);
  VectorNd qd = randomVector(model.qdot_size, rng, 1.0);
  const VectorNd tau = VectorNd::Zero(model.qdot_size);
  auto energy = [&](const VectorNd& qq, const VectorNd& vv) {
    return Utils::CalcKineticEnergy(model, qq, vv) + Utils::CalcPotentialEnergy(model, qq);
  };
  auto acc = [&](const VectorNd& qq, const VectorNd& vv) {
    VectorNd a(model.qdot_size);
    ForwardDynamics(model, qq, vv, tau, a);
    return a;
  };
  const double e0 = energy(q, qd);
  const double h = 1e-3;
  double max_drift = 0.;
  for (int step = 0; step < 1000; ++step) {
    // RK4 on the Lie group: positions advance with integrate() along each stage velocity.
    const VectorNd k1v = acc(q, qd);
    const VectorNd v2 = qd + 0.5 * h * k1v;
    const VectorNd k2v = acc(integrate(model, q, qd, 0.5 * h), v2);
    const VectorNd v3 = qd + 0.5 * h * k2v;
    const VectorNd k3v = acc(integrate(model, q, v2, 0.5 * h), v3);
    const VectorNd v4 = qd + h * k3v;
    const VectorNd k4v = acc(integrate(model, q, v3, h), v4);
    q = integrate(model, q, (qd + 2. * v2 + 2. * v3 + v4) / 6., h);
    qd += h / 6. * (k1v + 2. * k2v + 2. * k3v + k4v);
    max_drift = std::max(max_drift, std::fabs(energy(q, qd) - e0));
  }
  EXPECT_LT(max_drift / std::fabs(e0), 1e-8) << "energy " << e0 << " drift " << max_drift;
}

// Single pendulum: I qdd = -m g l sin q with I = m l^2 + Izz.
TEST(HandComputed, Pendulum) {
  Model model;
  const double m = 2.0, l = 0.7, izz = 0.05;
  model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ),
                Body(m, Vector3d(0., -l, 0.), Vector3d(0.01, 0.01, izz)), "link");
  VectorNd q(1), qd(1), tau = VectorNd::Zero(1), qdd(1);
  q << 0.6;
  qd << 1.3;
  ForwardDynamics(model, q, qd, tau, qdd);
  EXPECT_NEAR(qdd[0], -m * 9.81 * l * std::sin(q[0]) / (m * l * l + izz), 1e-12);
}

// Point-mass double pendulum in relative angles: the textbook H, C and G.
TEST(HandComputed, DoublePendulum) {
  const double m1 = 1.5, m2 = 0.8, l1 = 0.9, l2 = 0.6, g = 9.81;
  Model model;
  const unsigned int upper =
      model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ),
                    Body(m1, Vector3d(0., -l1, 0.), Vector3d::Zero()), "upper");
  model.AddBody(upper, Xtrans(Vector3d(0., -l1, 0.)), Joint(JointTypeRevoluteZ),
                Body(m2, Vector3d(0., -l2, 0.), Vector3d::Zero()), "lower");
  VectorNd q(2), qd(2), qdd(2), tau(2);
  q << 0.4, -1.1;
  qd << 0.7, 1.9;
  qdd << -0.3, 2.2;
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  MatrixNd H_expected(2, 2);
  H_expected << m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2. * l1 * l2 * c2),
      m2 * (l2 * l2 + l1 * l2 * c2), m2 * (l2 * l2 + l1 * l2 * c2), m2 * l2 * l2;
  VectorNd C_expected(2);
  C_expected << -m2 * l1 * l2 * s2 * (2. * qd[0] * qd[1] + qd[1] * qd[1]),
      m2 * l1 * l2 * s2 * qd[0] * qd[0];
  VectorNd G_expected(2);
  G_expected << (m1 + m2) * g * l1 * std::sin(q[0]) + m2 * g * l2 * std::sin(q[0] + q[1]),
      m2 * g * l2 * std::sin(q[0] + q[1]);
  MatrixNd H = MatrixNd::Zero(2, 2);
  CompositeRigidBodyAlgorithm(model, q, H);
  EXPECT_LT((H - H_expected).norm(), 1e-12);
  InverseDynamics(model, q, qd, qdd, tau);
  EXPECT_TRUE(Near(VectorNd(H_expected * qdd + C_expected + G_expected), tau, 1e-12));
}

/// Builds the same 3-body chain with native multi-DoF joints or with their
/// emulated single-axis equivalents.
Model chainWith(const Joint& first, const Joint& second) {
  Model model;
  std::mt19937 rng(11);
  const Body b1 = randomBody(rng), b2 = randomBody(rng), b3 = randomBody(rng);
  const SpatialTransform X1 = randomTransform(rng), X2 = randomTransform(rng),
                         X3 = randomTransform(rng);
  unsigned int id = model.AddBody(0, X1, first, b1, "a");
  id = model.AddBody(id, X2, second, b2, "b");
  model.AddBody(id, X3, Joint(JointTypeRevoluteY), b3, "c");
  return model;
}

TEST(EmulatedJoints, EqualNativeJoints) {
  const SpatialVector RX(1, 0, 0, 0, 0, 0), RY(0, 1, 0, 0, 0, 0), RZ(0, 0, 1, 0, 0, 0);
  const SpatialVector TX(0, 0, 0, 1, 0, 0), TY(0, 0, 0, 0, 1, 0), TZ(0, 0, 0, 0, 0, 1);
  struct Case {
    Joint native;
    Joint emulated;
  };
  const std::vector<Case> cases = {
      {Joint(JointTypeEulerZYX), Joint(RZ, RY, RX)},
      {Joint(JointTypeEulerXYZ), Joint(RX, RY, RZ)},
      {Joint(JointTypeEulerYXZ), Joint(RY, RX, RZ)},
      {Joint(JointTypeEulerZXY), Joint(RZ, RX, RY)},
      {Joint(JointTypeTranslationXYZ), Joint(TX, TY, TZ)},
  };
  for (const Case& c : cases) {
    Model native = chainWith(c.native, Joint(JointTypeTranslationXYZ));
    Model emulated = chainWith(c.emulated, Joint(TX, TY, TZ));
    ASSERT_EQ(native.dof_count, emulated.dof_count);
    ASSERT_EQ(emulated.mBodies.size(), native.mBodies.size() + 4);  // 2 virtual bodies per joint
    std::mt19937 rng(5);
    const VectorNd q = randomVector(native.q_size, rng), qd = randomVector(native.qdot_size, rng),
                   tau = randomVector(native.qdot_size, rng);
    VectorNd qdd_n(native.qdot_size), qdd_e(native.qdot_size);
    ForwardDynamics(native, q, qd, tau, qdd_n);
    ForwardDynamics(emulated, q, qd, tau, qdd_e);
    EXPECT_TRUE(Near(qdd_n, qdd_e, kTol)) << JointMap[c.native.mJointType].name;
    MatrixNd Hn = MatrixNd::Zero(native.qdot_size, native.qdot_size), He = Hn;
    CompositeRigidBodyAlgorithm(native, q, Hn);
    CompositeRigidBodyAlgorithm(emulated, q, He);
    EXPECT_LT((Hn - He).norm(), kTol * Hn.norm());
    const unsigned int c_native = native.GetBodyId("c"), c_emulated = emulated.GetBodyId("c");
    EXPECT_TRUE(Near(CalcBodyToBaseCoordinates(native, q, c_native, Vector3d(0.1, 0.2, 0.3)),
                     CalcBodyToBaseCoordinates(emulated, q, c_emulated, Vector3d(0.1, 0.2, 0.3)),
                     kTol));
  }
}

// Fixed bodies are merged into their movable parent: the dynamics equal a
// model where the merged body was built by hand with Body::Join.
TEST(FixedBodies, EqualBodiesMergedByHand) {
  std::mt19937 rng(21);
  const Body upper = randomBody(rng), tool = randomBody(rng), tip = randomBody(rng),
             lower = randomBody(rng);
  const SpatialTransform X_tool = randomTransform(rng), X_tip = randomTransform(rng),
                         X_lower = randomTransform(rng);
  Model fixed;
  const unsigned int u =
      fixed.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), upper, "upper");
  const unsigned int t = fixed.AddBody(u, X_tool, Joint(JointTypeFixed), tool, "tool");
  const unsigned int p = fixed.AddBody(t, X_tip, Joint(JointTypeFixed), tip, "tip");
  fixed.AddBody(p, X_lower, Joint(JointTypeRevoluteX), lower, "lower");
  EXPECT_TRUE(fixed.IsFixedBodyId(t));
  EXPECT_TRUE(fixed.IsFixedBodyId(p));
  EXPECT_EQ(t, fixed.fixed_body_discriminator);
  EXPECT_EQ(fixed.GetParentBodyId(p), u);

  Body merged = upper;
  merged.Join(X_tool, tool);
  merged.Join(X_tip * X_tool, tip);
  Model by_hand;
  const unsigned int uh = by_hand.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), merged);
  by_hand.AddBody(uh, X_lower * X_tip * X_tool, Joint(JointTypeRevoluteX), lower);

  const VectorNd q = randomVector(2, rng), qd = randomVector(2, rng), tau = randomVector(2, rng);
  VectorNd a(2), b(2);
  ForwardDynamics(fixed, q, qd, tau, a);
  ForwardDynamics(by_hand, q, qd, tau, b);
  EXPECT_TRUE(Near(a, b, kTol));
  // A point on the fixed body "tip" is where the composed transform puts it.
  const Vector3d point(0.1, -0.2, 0.05);
  const Vector3d in_upper = (X_tip * X_tool).E.transpose() * point + (X_tip * X_tool).r;
  EXPECT_TRUE(Near(CalcBodyToBaseCoordinates(fixed, q, p, point),
                   CalcBodyToBaseCoordinates(by_hand, q, uh, in_upper), kTol));
  // Separate undoes Join.
  merged.Separate(X_tip * X_tool, tip);
  merged.Separate(X_tool, tool);
  EXPECT_NEAR(merged.mMass, upper.mMass, 1e-12);
  EXPECT_TRUE(Near(merged.mCenterOfMass, upper.mCenterOfMass, 1e-12));
  EXPECT_LT((merged.mInertia - upper.mInertia).norm(), 1e-12);
}

TEST(SparseLTL, FactorisationReproducesMassMatrix) {
  TreeOptions options;
  options.bodies = 9;
  Model model = randomTree(31, options);
  std::mt19937 rng(4);
  const VectorNd q = randomQ(model, rng);
  MatrixNd H = MatrixNd::Zero(model.qdot_size, model.qdot_size);
  CompositeRigidBodyAlgorithm(model, q, H);
  MatrixNd L = H;
  SparseFactorizeLTL(model, L);
  const MatrixNd Lower = L.triangularView<Eigen::Lower>();
  EXPECT_LT((Lower.transpose() * Lower - H).norm(), 1e-10 * H.norm());
  const VectorNd b = randomVector(model.qdot_size, rng);
  VectorNd x = b;
  SparseSolveLTx(model, L, x);
  SparseSolveLx(model, L, x);
  EXPECT_TRUE(Near(VectorNd(H.llt().solve(b)), x, 1e-10));
  VectorNd y = x;
  SparseMultiplyHx(model, L, y);
  EXPECT_TRUE(Near(b, y, 1e-10));
  // Only the ancestor entries of the lower triangle are read, as in RBDL.
  MatrixNd noisy = H;
  for (unsigned int k = 1; k <= model.qdot_size; ++k) {
    std::vector<bool> ancestor(model.qdot_size + 1, false);
    for (unsigned int i = k; i != 0; i = model.lambda_q[i])
      ancestor[i] = true;
    for (unsigned int j = 1; j <= model.qdot_size; ++j)
      if (j > k || !ancestor[j]) noisy(k - 1, j - 1) = 7.;
  }
  SparseFactorizeLTL(model, noisy);
  EXPECT_LT((noisy - L).norm(), 1e-14 * L.norm());
  MatrixNd singular = H;
  singular(2, 2) = -1.;
  EXPECT_ERROR(SparseFactorizeLTL(model, singular), Errors::RBDLInvalidParameterError,
               "SparseFactorizeLTL", "not positive definite");
}

}  // namespace
