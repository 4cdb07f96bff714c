// The joint-space inertia matrix of the CRBA against its definition
// H = sum_k J_k^T I_k J_k (J_k the body spatial Jacobian in body coordinates),
// and the single-axis fast paths of CRBA, RNEA and ABA (RevoluteX/Y/Z) against
// the general-axis code (the same joints as JointTypeRevolute with axes
// e_x, e_y, e_z, and as -e_x), to 1e-12.
#include <gtest/gtest.h>
#include <rbdl/rbdl.h>

#include "test_helpers.h"

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;
using namespace sinew_test;

namespace {

/// H = sum over the movable bodies of J_k^T I_k J_k: twice the kinetic energy
/// as a quadratic form in qdot.
MatrixNd inertiaMatrixFromJacobians(Model& model, const VectorNd& q) {
  const unsigned int n = model.qdot_size;
  MatrixNd H = MatrixNd::Zero(n, n);
  for (unsigned int k = 1; k < model.mBodies.size(); ++k) {
    MatrixNd J = MatrixNd::Zero(6, n);
    CalcBodySpatialJacobian(model, q, k, J);
    H += J.transpose() * model.I[k].toMatrix() * J;
  }
  return H;
}

double maxAbsDifference(const MatrixNd& a, const MatrixNd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

/// A branched tree of single-axis revolute joints. With `general_axes`
/// each RevoluteX/Y/Z joint is replaced by JointTypeRevolute about the same
/// unit axis, which takes the general code paths; `flip` turns every
/// third joint about -e_x (a joint of type JointTypeHelical without pitch).
Model revoluteTree(bool general_axes, bool flip) {
  std::mt19937 rng(11);
  Model model;
  model.gravity = Vector3d(0.3, -9.81, 0.2);
  std::vector<unsigned int> ids{0};
  for (int k = 0; k < 9; ++k) {
    const int axis = k % 3;
    Joint joint;
    if (flip && k % 3 == 0) {
      joint = Joint(SpatialVector(-1., 0., 0., 0., 0., 0.));
    } else if (general_axes) {
      joint = Joint(JointTypeRevolute, Vector3d::Unit(axis));
    } else {
      joint = Joint(static_cast<JointType>(JointTypeRevoluteX + axis));
    }
    const unsigned int parent = ids[static_cast<size_t>(k) / 2];
    ids.push_back(model.AddBody(parent, randomTransform(rng), joint, randomBody(rng)));
  }
  return model;
}

}  // namespace

TEST(CRBAReference, EqualsSumOfJacobianProductsOnRandomTrees) {
  for (auto& entry : testModels()) {
    Model& model = entry.second;
    std::mt19937 rng(5);
    const VectorNd q = randomQ(model, rng);
    const unsigned int n = model.qdot_size;
    const MatrixNd H_ref = inertiaMatrixFromJacobians(model, q);
    const double scale = std::max(1., H_ref.cwiseAbs().maxCoeff());

    MatrixNd H = MatrixNd::Zero(n, n);
    Data data(model);
    CompositeRigidBodyAlgorithm(model, data, q, H);
    EXPECT_LE(maxAbsDifference(H, H_ref), 1e-12 * scale) << entry.first << " (Data form)";

    MatrixNd H_rbdl = MatrixNd::Zero(n, n);
    CompositeRigidBodyAlgorithm(model, q, H_rbdl);
    EXPECT_LE(maxAbsDifference(H_rbdl, H_ref), 1e-12 * scale) << entry.first << " (RBDL form)";
  }
}

TEST(CRBAReference, UnitAxisJointsEqualGeneralAxisJoints) {
  for (bool flip : {false, true}) {
    Model unit = revoluteTree(false, flip);
    Model general = revoluteTree(true, flip);
    ASSERT_EQ(unit.mJoints[2].mJointType, JointTypeRevoluteY);
    ASSERT_EQ(general.mJoints[2].mJointType, JointTypeRevolute);
    const unsigned int n = unit.qdot_size;
    std::mt19937 rng(23);
    const VectorNd q = randomQ(unit, rng), qd = randomVector(n, rng), qdd = randomVector(n, rng);

    MatrixNd H_unit = MatrixNd::Zero(n, n), H_general = MatrixNd::Zero(n, n);
    CompositeRigidBodyAlgorithm(unit, q, H_unit);
    CompositeRigidBodyAlgorithm(general, q, H_general);
    const double scale = std::max(1., H_general.cwiseAbs().maxCoeff());
    EXPECT_LE(maxAbsDifference(H_unit, H_general), 1e-12 * scale) << "flip " << flip;
    EXPECT_LE(maxAbsDifference(H_unit, inertiaMatrixFromJacobians(unit, q)), 1e-12 * scale);

    VectorNd tau_unit(n), tau_general(n);
    InverseDynamics(unit, q, qd, qdd, tau_unit);
    InverseDynamics(general, q, qd, qdd, tau_general);
    const double tau_scale = std::max(1., tau_general.cwiseAbs().maxCoeff());
    EXPECT_LE((tau_unit - tau_general).cwiseAbs().maxCoeff(), 1e-12 * tau_scale);

    VectorNd qdd_unit(n), qdd_general(n);
    ForwardDynamics(unit, q, qd, tau_general, qdd_unit);
    ForwardDynamics(general, q, qd, tau_general, qdd_general);
    EXPECT_LE((qdd_unit - qdd).cwiseAbs().maxCoeff(),
              1e-10 * std::max(1., qdd.cwiseAbs().maxCoeff()));
    EXPECT_LE((qdd_unit - qdd_general).cwiseAbs().maxCoeff(),
              1e-10 * std::max(1., qdd.cwiseAbs().maxCoeff()));
  }
}
