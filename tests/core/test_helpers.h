// Shared helpers of the core tests: seeded random models of every joint
// type, random states, tolerant comparisons and finite differences.
#ifndef SINEW_TEST_HELPERS_H
#define SINEW_TEST_HELPERS_H

#include <gtest/gtest.h>
#include <rbdl/rbdl.h>

#include <random>
#include <string>
#include <vector>

namespace sinew_test {

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

/// |a - b| <= tol * max(1, |a|), printed with both values on failure.
template <typename A, typename B>
::testing::AssertionResult Near(const A& a, const B& b, double tol) {
  const double err = (a - b).norm();
  const double scale = std::max(1.0, static_cast<double>(a.norm()));
  if (err <= tol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "difference " << err << " > " << tol << " * " << scale
                                       << "\n a = " << a.transpose() << "\n b = " << b.transpose();
}

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Vector3d randomVector3(std::mt19937& rng, double scale) {
  return Vector3d(uniform(rng, -scale, scale), uniform(rng, -scale, scale),
                  uniform(rng, -scale, scale));
}

inline Vector3d randomUnitVector(std::mt19937& rng) {
  Vector3d v;
  do
    v = randomVector3(rng, 1.0);
  while (v.norm() < 0.2);
  return Vector3d(v.normalized());
}

inline Quaternion randomQuaternion(std::mt19937& rng) {
  Vector4d v;
  do
    v = Vector4d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                 uniform(rng, -1, 1));
  while (v.norm() < 0.2);
  return Quaternion(Vector4d(v.normalized()));
}

inline SpatialTransform randomTransform(std::mt19937& rng) {
  return SpatialTransform(randomQuaternion(rng).toMatrix(), randomVector3(rng, 0.5));
}

inline Body randomBody(std::mt19937& rng) {
  Eigen::Matrix3d A;
  for (int k = 0; k < 9; ++k)
    A(k / 3, k % 3) = uniform(rng, -0.3, 0.3);
  const Matrix3d inertia = A * A.transpose() + 0.05 * Matrix3d::Identity();
  return Body(uniform(rng, 0.5, 2.0), randomVector3(rng, 0.3), inertia);
}

/// All joint kinds the random trees use.
enum class JointKind {
  RevoluteX,
  RevoluteY,
  RevoluteZ,
  Revolute,
  Prismatic,
  Helical,
  Spherical,
  EulerZYX,
  EulerXYZ,
  EulerYXZ,
  EulerZXY,
  TranslationXYZ,
  Emulated2,
  Emulated3,
  Emulated6,
  Fixed,
  Count
};

inline Joint makeJoint(JointKind kind, std::mt19937& rng) {
  const auto rot = [&](const Vector3d& a) { return SpatialVector(a[0], a[1], a[2], 0., 0., 0.); };
  const auto trans = [&](const Vector3d& a) { return SpatialVector(0., 0., 0., a[0], a[1], a[2]); };
  switch (kind) {
    case JointKind::RevoluteX:
      return Joint(JointTypeRevoluteX);
    case JointKind::RevoluteY:
      return Joint(JointTypeRevoluteY);
    case JointKind::RevoluteZ:
      return Joint(JointTypeRevoluteZ);
    case JointKind::Revolute:
      return Joint(JointTypeRevolute, randomUnitVector(rng));
    case JointKind::Prismatic:
      return Joint(JointTypePrismatic, randomUnitVector(rng));
    case JointKind::Helical: {
      const Vector3d a = randomUnitVector(rng);
      const Vector3d t = randomVector3(rng, 0.3);
      return Joint(SpatialVector(a[0], a[1], a[2], t[0], t[1], t[2]));
    }
    case JointKind::Spherical:
      return Joint(JointTypeSpherical);
    case JointKind::EulerZYX:
      return Joint(JointTypeEulerZYX);
    case JointKind::EulerXYZ:
      return Joint(JointTypeEulerXYZ);
    case JointKind::EulerYXZ:
      return Joint(JointTypeEulerYXZ);
    case JointKind::EulerZXY:
      return Joint(JointTypeEulerZXY);
    case JointKind::TranslationXYZ:
      return Joint(JointTypeTranslationXYZ);
    case JointKind::Emulated2:
      return Joint(rot(randomUnitVector(rng)), trans(randomUnitVector(rng)));
    case JointKind::Emulated3:
      return Joint(rot(randomUnitVector(rng)), rot(randomUnitVector(rng)),
                   trans(randomUnitVector(rng)));
    case JointKind::Emulated6:
      return Joint(trans(Vector3d(1, 0, 0)), trans(Vector3d(0, 1, 0)), trans(Vector3d(0, 0, 1)),
                   rot(Vector3d(0, 0, 1)), rot(Vector3d(0, 1, 0)), rot(Vector3d(1, 0, 0)));
    case JointKind::Fixed:
      return Joint(JointTypeFixed);
    default:
      return Joint(JointTypeRevoluteZ);
  }
}

struct TreeOptions {
  int bodies = 8;
  bool floating_base = false;
  bool branched = true;
  bool with_fixed = true;
  std::vector<JointKind> kinds;  ///< empty: all kinds
};

/// A random tree: body k attaches to a random earlier body (branched) or to
/// body k-1 (chain), through a random joint kind, at a random frame.
inline Model randomTree(unsigned int seed, const TreeOptions& options) {
  std::mt19937 rng(seed);
  Model model;
  model.gravity = Vector3d(0.3, -9.81, 0.2);
  std::vector<unsigned int> ids{0};
  if (options.floating_base)
    ids[0] = model.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), randomBody(rng),
                           "floating_base");
  std::vector<JointKind> kinds = options.kinds;
  if (kinds.empty())
    for (int k = 0; k < static_cast<int>(JointKind::Count); ++k)
      if (options.with_fixed || static_cast<JointKind>(k) != JointKind::Fixed)
        kinds.push_back(static_cast<JointKind>(k));
  for (int b = 0; b < options.bodies; ++b) {
    const unsigned int parent =
        options.branched ? ids[std::uniform_int_distribution<size_t>(0, ids.size() - 1)(rng)]
                         : ids.back();
    const JointKind kind = kinds[std::uniform_int_distribution<size_t>(0, kinds.size() - 1)(rng)];
    const unsigned int id = model.AddBody(parent, randomTransform(rng), makeJoint(kind, rng),
                                          randomBody(rng), "body" + std::to_string(b));
    ids.push_back(id);
  }
  return model;
}

/// Random q (unit quaternions for spherical joints), qdot-sized vectors.
inline VectorNd randomQ(const Model& model, std::mt19937& rng) {
  VectorNd q(model.q_size);
  for (int k = 0; k < q.size(); ++k)
    q[k] = uniform(rng, -1.0, 1.0);
  for (unsigned int i = 1; i < model.mJoints.size(); ++i)
    if (model.mJoints[i].mJointType == JointTypeSpherical)
      model.SetQuaternion(i, randomQuaternion(rng), q);
  return q;
}

inline VectorNd randomVector(unsigned int size, std::mt19937& rng, double scale = 1.0) {
  VectorNd v(size);
  for (unsigned int k = 0; k < size; ++k)
    v[k] = uniform(rng, -scale, scale);
  return v;
}

/// q "plus" h * v: adds coordinates, rotates quaternions by the body-frame
/// rotation vector of their spherical joint.
inline VectorNd integrate(const Model& model, const VectorNd& q, const VectorNd& v, double h) {
  VectorNd out = q;
  for (unsigned int i = 1; i < model.mJoints.size(); ++i) {
    const Joint& joint = model.mJoints[i];
    if (joint.mJointType == JointTypeSpherical) {
      const Vector3d omega = h * v.segment<3>(joint.q_index);
      Quaternion quat = model.GetQuaternion(i, q);
      if (omega.norm() > 0.)
        quat = quat * Quaternion::fromAxisAngle(omega.normalized(), omega.norm());
      model.SetQuaternion(i, quat, out);
    } else {
      out.segment(joint.q_index, joint.mDoFCount) += h * v.segment(joint.q_index, joint.mDoFCount);
    }
  }
  return out;
}

/// The seeded random trees every identity test runs on.
inline std::vector<std::pair<std::string, Model> > testModels() {
  std::vector<std::pair<std::string, Model> > models;
  for (unsigned int seed = 1; seed <= 4; ++seed) {
    TreeOptions chain;
    chain.branched = false;
    chain.bodies = 6;
    models.emplace_back("chain_fixed_base_seed" + std::to_string(seed), randomTree(seed, chain));
    TreeOptions tree;
    tree.bodies = 10;
    models.emplace_back("tree_fixed_base_seed" + std::to_string(seed),
                        randomTree(100 + seed, tree));
    tree.floating_base = true;
    models.emplace_back("tree_floating_base_seed" + std::to_string(seed),
                        randomTree(200 + seed, tree));
  }
  return models;
}

/// max |value - reference| / (1 + max |reference|).
inline double relativeError(const MatrixNd& value, const MatrixNd& reference) {
  return (value - reference).cwiseAbs().maxCoeff() / (1. + reference.cwiseAbs().maxCoeff());
}

/// Trees of every joint kind with a constant motion subspace and without a
/// quaternion (those need the tangent-space check of test_derivatives.cc).
inline std::vector<std::pair<std::string, Model> > coordinateModels() {
  std::vector<std::pair<std::string, Model> > models;
  TreeOptions options;
  options.kinds = {JointKind::RevoluteX,      JointKind::RevoluteY, JointKind::RevoluteZ,
                   JointKind::Revolute,       JointKind::Prismatic, JointKind::Emulated2,
                   JointKind::TranslationXYZ, JointKind::Emulated3, JointKind::Emulated6,
                   JointKind::Fixed};
  for (unsigned int s = 1; s <= 3; ++s) {
    options.bodies = 9;
    options.branched = true;
    models.emplace_back("tree_seed" + std::to_string(s), randomTree(300 + s, options));
    options.branched = false;
    options.bodies = 6;
    models.emplace_back("chain_seed" + std::to_string(s), randomTree(400 + s, options));
  }
  return models;
}

/// A revolute joint about `axis` through RBDL's CustomJoint contract: it takes
/// the general code paths of every algorithm, the reference of the fast paths.
struct CustomAxisRevolute : public CustomJoint {
  explicit CustomAxisRevolute(const Vector3d& rotation_axis) : axis(rotation_axis) {
    mDoFCount = 1;
    S = MatrixNd::Zero(6, 1);
    S.block<3, 1>(0, 0) = axis;
    d_u = MatrixNd::Zero(1, 1);
  }
  void jcalc(Model& model, unsigned int joint_id, const VectorNd& q,
             const VectorNd& qdot) override {
    const unsigned int qi = model.mJoints[joint_id].q_index;
    model.X_J[joint_id] = Xrot(q[qi], axis);
    model.v_J[joint_id] = S * qdot[qi];
    model.c_J[joint_id].setZero();
  }
  void jcalc_X_lambda_S(Model& model, unsigned int joint_id, const VectorNd& q) override {
    model.X_lambda[joint_id] = Xrot(q[model.mJoints[joint_id].q_index], axis) * model.X_T[joint_id];
  }
  Vector3d axis;
};

}  // namespace sinew_test

/// Expects `statement` to throw ErrorType whose message contains every `part`.
#define EXPECT_ERROR(statement, ErrorType, ...)                                     \
  do {                                                                              \
    try {                                                                           \
      statement;                                                                    \
      ADD_FAILURE() << "no exception from " #statement;                             \
    } catch (const ErrorType& e) {                                                  \
      for (const std::string& part : std::vector<std::string>{__VA_ARGS__})         \
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos)              \
            << "message '" << e.what() << "' lacks '" << part << "'";               \
    } catch (const std::exception& e) {                                             \
      ADD_FAILURE() << "wrong exception type from " #statement << ": " << e.what(); \
    }                                                                               \
  } while (0)

#endif
