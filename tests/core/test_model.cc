// Model construction: ids, names, q layout, emulated joints, fixed bodies,
// joint frames, quaternions and runtime inertia updates.
#include <rbdl/tpl/JointTpl.h>

#include "test_helpers.h"

using namespace sinew_test;

namespace {

TEST(Model, DefaultsFollowRbdl) {
  Model model;
  EXPECT_EQ(model.mBodies.size(), 1u);
  EXPECT_EQ(model.dof_count, 0u);
  EXPECT_EQ(model.q_size, 0u);
  EXPECT_EQ(model.GetBodyId("ROOT"), 0u);
  EXPECT_EQ(model.fixed_body_discriminator, std::numeric_limits<unsigned int>::max() / 2);
  EXPECT_TRUE(Near(Vector3d(0., -9.81, 0.), model.gravity, 0.));
  EXPECT_EQ(model.GetBodyId("nope"), std::numeric_limits<unsigned int>::max());
  EXPECT_EQ(rbdl_get_api_version(), RBDL_API_VERSION);
  EXPECT_NO_THROW(rbdl_check_api_version(RBDL_API_VERSION));
  EXPECT_THROW(rbdl_check_api_version(2 << 16), Errors::RBDLError);
}

TEST(Model, FloatingBaseLayoutPutsQuaternionWAtTheEnd) {
  Model model;
  std::mt19937 rng(1);
  const unsigned int base =
      model.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), randomBody(rng), "pelvis");
  const unsigned int ball = model.AddBody(base, Xtrans(Vector3d(0., 0.1, 0.)),
                                          Joint(JointTypeSpherical), randomBody(rng), "ball");
  const unsigned int hinge = model.AddBody(ball, Xtrans(Vector3d(0., 0.2, 0.)),
                                           Joint(JointTypeRevoluteX), randomBody(rng), "hinge");
  EXPECT_EQ(model.dof_count, 10u);
  EXPECT_EQ(model.qdot_size, 10u);
  EXPECT_EQ(model.q_size, 12u);
  EXPECT_EQ(base, 2u);  // one virtual body for the translation part
  EXPECT_TRUE(model.mBodies[1].mIsVirtual);
  EXPECT_EQ(model.GetParentBodyId(base), 0u);
  EXPECT_EQ(model.GetParentBodyId(ball), base);
  EXPECT_EQ(model.mJoints[hinge].q_index, 9u);
  EXPECT_EQ(model.multdof3_w_index[base], 10u);
  EXPECT_EQ(model.multdof3_w_index[ball], 11u);
  EXPECT_EQ(model.GetBodyName(ball), "ball");
  EXPECT_EQ(model.GetBodyName(1), "");
  VectorNd q = VectorNd::Zero(model.q_size);
  const Quaternion quat = randomQuaternion(rng);
  model.SetQuaternion(ball, quat, q);
  EXPECT_DOUBLE_EQ(q[11], quat[3]);
  EXPECT_DOUBLE_EQ(q[6], quat[0]);
  EXPECT_TRUE(Near(quat, model.GetQuaternion(ball, q), 0.));
  EXPECT_THROW(model.GetQuaternion(hinge, q), Errors::RBDLInvalidParameterError);
  // Expanded parent array: the hinge DoF (index 9, 1-based 10) follows the ball's last DoF.
  EXPECT_EQ(model.lambda_q[10], 9u);
  EXPECT_EQ(model.lambda_q[1], 0u);
}

TEST(Model, AddBodyCachesJointAxesAndDofRuns) {
  // A floating base, a branch of two legs, and joints on both sides of the
  // signed-axis classification: Revolute about -e_y and +e_z, a zero-pitch
  // Helical joint about -e_x (URDF's axis "-1 0 0"), a pitched Helical one, a
  // Revolute joint about a slanted axis, a Prismatic joint and RevoluteY.
  Model model;
  std::mt19937 rng(2);
  const unsigned int base =
      model.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), randomBody(rng), "base");
  const Joint minus_y(JointTypeRevolute, Vector3d(0., -1., 0.));
  const Joint plus_z(JointTypeRevolute, Vector3d(0., 0., 1.));
  const Joint helical_minus_x(SpatialVector(-1., 0., 0., 0., 0., 0.));
  Joint pitched(SpatialVector(0., 0., 1., 0., 0., 0.1));
  pitched.mJointType = JointTypeHelical;
  const Joint slanted(JointTypeRevolute, Vector3d(0.6, 0.8, 0.));
  const Joint slide(JointTypePrismatic, Vector3d(1., 0., 0.));
  unsigned int parent = base;
  for (const Joint* joint : {&minus_y, &plus_z, &helical_minus_x})
    parent = model.AddBody(parent, Xtrans(Vector3d(0., 0.1, 0.)), *joint, randomBody(rng));
  parent = base;
  for (const Joint* joint : {static_cast<const Joint*>(&pitched), &slanted, &slide})
    parent = model.AddBody(parent, Xtrans(Vector3d(0., 0., 0.1)), *joint, randomBody(rng));
  model.AddBody(parent, SpatialTransform(), Joint(JointTypeRevoluteY), randomBody(rng));

  ASSERT_EQ(model.joint_rotation_axis.size(), model.mJoints.size());
  EXPECT_FALSE(Internal::unitRotationAxis(model, 0));  // the root
  const std::vector<std::pair<int, double> > expected = {
      {-1, 1.}, {-1, 1.},                    // translation and spherical parts of the base
      {1, -1.}, {2, 1.},  {0, -1.},          // first leg
      {-1, 1.}, {-1, 1.}, {-1, 1.}, {1, 1.}  // second leg
  };
  ASSERT_EQ(model.mJoints.size(), expected.size() + 1);
  for (unsigned int i = 1; i < model.mJoints.size(); ++i) {
    const Internal::CoordinateRotationAxis axis = Internal::unitRotationAxis(model, i);
    EXPECT_EQ(axis.index, expected[i - 1].first) << "body " << i;
    if (axis) {
      EXPECT_EQ(axis.sign, expected[i - 1].second) << "body " << i;
    }
    EXPECT_EQ(axis.index, Internal::unitRotationAxis(model.mJoints[i]).index) << "body " << i;
  }

  // DoFs 0-5 (base), 6-8 (first leg) form one run; the second leg starts a
  // new run at 9, as its parent is DoF 5 and not 8.
  const std::vector<int> expected_starts = {0, 0, 0, 0, 0, 0, 0, 0, 0, 9, 9, 9, 9};
  EXPECT_EQ(model.dof_chain_start, expected_starts);
  const Model copy = model;
  EXPECT_EQ(copy.dof_chain_start, expected_starts);
  EXPECT_EQ(Internal::unitRotationAxis(copy, 3).index, 1);
  // The runs from DoF 12 to the root: [9, 12], then [0, 5].
  std::vector<std::pair<int, int> > runs;
  Internal::forEachRunToRoot(model.lambda_q, model.dof_chain_start, 12,
                             [&](int first, int last) { runs.emplace_back(first, last); });
  const std::vector<std::pair<int, int> > expected_runs = {{9, 12}, {0, 5}};
  EXPECT_EQ(runs, expected_runs);
}

TEST(Model, EmulatedJointsCreateVirtualBodies) {
  Model model;
  const Joint joint(SpatialVector(0, 0, 1, 0, 0, 0), SpatialVector(0, 0, 0, 1, 0, 0),
                    SpatialVector(0, 1, 0, 0, 0, 0));
  EXPECT_EQ(joint.mJointType, JointType3DoF);
  EXPECT_EQ(joint.mDoFCount, 3u);
  const unsigned int id = model.AddBody(0, Xtrans(Vector3d(1., 0., 0.)), joint,
                                        Body(1., Vector3d::Zero(), Vector3d(1., 1., 1.)), "end");
  EXPECT_EQ(id, 3u);
  EXPECT_TRUE(model.mBodies[1].mIsVirtual);
  EXPECT_TRUE(model.mBodies[2].mIsVirtual);
  EXPECT_FALSE(model.mBodies[3].mIsVirtual);
  EXPECT_EQ(model.GetParentBodyId(id), 0u);
  EXPECT_TRUE(Near(Vector3d(1., 0., 0.), model.GetJointFrame(id).r, 0.));
  model.SetJointFrame(id, Xtrans(Vector3d(2., 0., 0.)));
  EXPECT_TRUE(Near(Vector3d(2., 0., 0.), model.X_T[1].r, 0.));
  EXPECT_EQ(model.mJoints[1].mJointType, JointTypeRevoluteZ);
  EXPECT_EQ(model.mJoints[2].mJointType, JointTypePrismatic);
  EXPECT_EQ(model.mJoints[3].mJointType, JointTypeRevoluteY);
}

TEST(Model, JointConstructorsInferTypes) {
  EXPECT_EQ(Joint(SpatialVector(1, 0, 0, 0, 0, 0)).mJointType, JointTypeRevoluteX);
  EXPECT_EQ(Joint(SpatialVector(0, 0, 0, 0, 1, 0)).mJointType, JointTypePrismatic);
  EXPECT_EQ(Joint(SpatialVector(0, 0, 1, 0, 0, 0.1)).mJointType, JointTypeHelical);
  EXPECT_EQ(Joint(JointTypeRevolute, Vector3d(0., 1., 0.)).mJointAxes[0],
            SpatialVector(0, 1, 0, 0, 0, 0));
  EXPECT_EQ(Joint(JointTypePrismatic, Vector3d(0., 1., 0.)).mJointAxes[0],
            SpatialVector(0, 0, 0, 0, 1, 0));
  EXPECT_EQ(Joint(JointTypeSpherical).mDoFCount, 3u);
  EXPECT_EQ(Joint(JointTypeCustom, 2).mDoFCount, 2u);
  EXPECT_EQ(Joint(JointTypeFixed).mDoFCount, 0u);
  EXPECT_STREQ(JointMap[JointTypeEulerZYX].name, "EulerZYX");
  EXPECT_STREQ(AxisMap[3], "Tx");
}

TEST(Model, FixedBodiesKeepNamesAndChainToMovableParent) {
  Model model;
  const Body body(1., Vector3d(0.1, 0., 0.), Vector3d(0.1, 0.1, 0.1));
  const unsigned int a = model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ), body, "a");
  const unsigned int f1 =
      model.AddBody(a, Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeFixed), body, "f1");
  const unsigned int f2 =
      model.AddBody(f1, Xtrans(Vector3d(0., 1., 0.)), Joint(JointTypeFixed), body, "f2");
  EXPECT_EQ(f1, model.fixed_body_discriminator);
  EXPECT_EQ(f2, model.fixed_body_discriminator + 1);
  EXPECT_EQ(model.GetBodyId("f2"), f2);
  EXPECT_EQ(model.GetBodyName(f2), "f2");
  EXPECT_EQ(model.mFixedBodies[1].mMovableParent, a);
  EXPECT_TRUE(Near(Vector3d(1., 1., 0.), model.mFixedBodies[1].mParentTransform.r, 1e-15));
  EXPECT_NEAR(model.mBodies[a].mMass, 3.0, 1e-15);
  EXPECT_EQ(model.previously_added_body_id, f2);
  EXPECT_THROW(model.SetJointFrame(f2, SpatialTransform()), Errors::RBDLInvalidParameterError);
  const unsigned int b = model.AppendBody(SpatialTransform(), Joint(JointTypeRevoluteX), body, "b");
  EXPECT_EQ(model.lambda[b], a);
  EXPECT_TRUE(Near(Vector3d(1., 1., 0.), model.X_T[b].r, 1e-15));
  VectorNd q = VectorNd::Zero(2);
  q[0] = M_PI / 2;
  UpdateKinematicsCustom(model, &q, NULL, NULL);
  EXPECT_TRUE(Near(Vector3d(-1., 1., 0.), model.mFixedBodies[1].mBaseTransform.r, 1e-12));
}

TEST(Model, RuntimeInertiaUpdatesChangeDynamics) {
  Model model;
  const unsigned int id = model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ),
                                        Body(1., Vector3d(0., -1., 0.), Vector3d::Zero()), "link");
  VectorNd q = VectorNd::Zero(1), qd = VectorNd::Zero(1), tau = VectorNd::Ones(1), qdd(1);
  ForwardDynamics(model, q, qd, tau, qdd);
  EXPECT_NEAR(qdd[0], 1.0, 1e-12);
  model.SetBodyMass(id, 2.0);
  ForwardDynamics(model, q, qd, tau, qdd);
  EXPECT_NEAR(qdd[0], 0.5, 1e-12);
  model.SetBodyCenterOfMass(id, Vector3d(0., -2., 0.));
  ForwardDynamics(model, q, qd, tau, qdd);
  EXPECT_NEAR(qdd[0], 1.0 / 8.0, 1e-12);
  model.SetBodyInertia(id, Matrix3d(0., 0., 0., 0., 0., 0., 0., 0., 2.));
  ForwardDynamics(model, q, qd, tau, qdd);
  EXPECT_NEAR(qdd[0], 0.1, 1e-12);
  model.SetBodyInertialParameters(id, 1.0, Matrix3d::Zero(), Vector3d(0., -1., 0.));
  ForwardDynamics(model, q, qd, tau, qdd);
  EXPECT_NEAR(qdd[0], 1.0, 1e-12);
}

TEST(Model, CustomJointEqualsBuiltInJoint) {
  std::mt19937 rng(13);
  const Body b1 = randomBody(rng), b2 = randomBody(rng);
  const SpatialTransform X1 = randomTransform(rng), X2 = randomTransform(rng);
  CustomAxisRevolute custom(Vector3d::UnitZ());
  Model with_custom, native;
  const unsigned int c1 = with_custom.AddBodyCustomJoint(0, X1, &custom, b1, "c");
  with_custom.AddBody(c1, X2, Joint(JointTypeEulerZYX), b2, "d");
  const unsigned int n1 = native.AddBody(0, X1, Joint(JointTypeRevoluteZ), b1, "c");
  native.AddBody(n1, X2, Joint(JointTypeEulerZYX), b2, "d");
  const VectorNd q = randomVector(4, rng), qd = randomVector(4, rng), qdd = randomVector(4, rng);
  VectorNd tau_c(4), tau_n(4), qdd_c(4);
  InverseDynamics(with_custom, q, qd, qdd, tau_c);
  InverseDynamics(native, q, qd, qdd, tau_n);
  EXPECT_TRUE(Near(tau_n, tau_c, 1e-12));
  ForwardDynamics(with_custom, q, qd, tau_c, qdd_c);
  EXPECT_TRUE(Near(qdd, qdd_c, 1e-10));
  MatrixNd Hc = MatrixNd::Zero(4, 4), Hn = Hc;
  CompositeRigidBodyAlgorithm(with_custom, q, Hc);
  CompositeRigidBodyAlgorithm(native, q, Hn);
  EXPECT_LT((Hc - Hn).norm(), 1e-12);
  MatrixNd Gc = MatrixNd::Zero(3, 4), Gn = Gc;
  CalcPointJacobian(with_custom, q, with_custom.GetBodyId("d"), Vector3d(0.1, 0.2, 0.3), Gc);
  CalcPointJacobian(native, q, native.GetBodyId("d"), Vector3d(0.1, 0.2, 0.3), Gn);
  EXPECT_LT((Gc - Gn).norm(), 1e-12);
  // Custom joints write into the Model, so a separate Data is refused with a clear error.
  Data data(with_custom);
  VectorNd out(4);
  EXPECT_THROW(ForwardDynamics(with_custom, data, q, qd, tau_c, out),
               Errors::RBDLMissingImplementationError);
}

TEST(Body, GyrationRadiiConstructorPutsValuesOnTheDiagonal) {
  const Body body(2., Vector3d(1., 2., 3.), Vector3d(0.1, 0.2, 0.3));
  EXPECT_TRUE(Near(Matrix3d(0.1, 0., 0., 0., 0.2, 0., 0., 0., 0.3), body.mInertia, 0.));
  EXPECT_FALSE(body.mIsVirtual);
  const Matrix3d R = rotz(0.3);
  EXPECT_LT(
      (Body::TransformInertiaToBodyFrame(body.mInertia, R) - R * body.mInertia * R.transpose())
          .norm(),
      1e-15);
}

}  // namespace
