// Sinew: helpers shared by the templated algorithms (scalar casts and the
// argument checks that stay on in Release builds).
#ifndef RBDL_TPL_COMMON_H
#define RBDL_TPL_COMMON_H

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <type_traits>

#include "rbdl/Model.h"
#include "rbdl/rbdl_errors.h"

namespace RigidBodyDynamics {
namespace Internal {

/// Model parameters are double; the algorithms run on T. For T = double the
/// cast is a reference, so the double instantiation copies nothing.
template <typename T, typename Obj>
inline decltype(auto) castScalar(const Obj& object) {
  if constexpr (std::is_same<T, double>::value) {
    return (object);
  } else {
    return object.template cast<T>();
  }
}

/// v.segment<C>(start) when C is a compile-time size, v.segment(start, n) otherwise.
template <int C, typename V>
inline auto fixedSegment(V&& v, Eigen::Index start, Eigen::Index n) {
  if constexpr (C == Eigen::Dynamic) {
    return v.segment(start, n);
  } else {
    (void)n;
    return v.template segment<C>(start);
  }
}

/// The double value of a scalar (the value part of an AD scalar).
inline double scalarValue(double x) {
  return x;
}
template <typename T>
inline double scalarValue(const T& x) {
  return static_cast<double>(x.value());
}

/// True when `data` is the state stored inside `model` (the RBDL-style call).
template <typename T>
inline bool isModelOwnData(const Model& model, const DataTpl<T>& data) {
  if constexpr (std::is_same<T, double>::value) {
    return static_cast<const DataTpl<double>*>(&model) == &data;
  } else {
    (void)model;
    (void)data;
    return false;
  }
}

[[noreturn]] RBDL_DLLAPI void throwDataMismatch(const char* function, const Model& model,
                                                std::uint64_t data_revision,
                                                std::size_t data_bodies);

/// Checks in O(1) that `data` was made for `model` as it is now (see
/// DataTpl::model_revision), raising RBDLDataMismatchError otherwise. A Data
/// of the model whose members wait for resize() (the Model's own Data after
/// AddBody, or a copy of it) is sized here, once.
template <typename T>
inline void checkData(const char* function, const Model& model, DataTpl<T>& data) {
  if (data.model_revision != model.structure_revision)
    throwDataMismatch(function, model, data.model_revision, data.v.size());
  if (!data.members_sized) {
    data.resize(model);
  } else if (data.v.size() != model.mBodies.size()) {
    throwDataMismatch(function, model, data.model_revision, data.v.size());
  }
}

/// Q "plus" a joint-velocity step delta (size qdot_size): coordinates add,
/// spherical joints turn by the body-frame rotation vector (q <- q exp(delta)).
RBDL_DLLAPI Math::VectorNd integrateJointStep(const Model& model, const Math::VectorNd& Q,
                                              const Math::VectorNd& delta);

[[noreturn]] RBDL_DLLAPI void throwCustomJointNeedsModelData(const Model& model, unsigned int i);

/// Custom joints keep their state in the Model (RBDL's CustomJoint contract):
/// only the Model's own Data may use them.
template <typename T>
inline void requireModelDataForCustomJoint(const Model& model, const DataTpl<T>& data,
                                           unsigned int i) {
  if (!isModelOwnData(model, data)) throwCustomJointNeedsModelData(model, i);
}

[[noreturn]] RBDL_DLLAPI void throwSizeMismatch(const char* function, const char* argument,
                                                long actual_rows, long actual_cols,
                                                long expected_rows, long expected_cols,
                                                const char* expected_what);
[[noreturn]] RBDL_DLLAPI void throwNonFinite(const char* function, const char* argument, long index,
                                             double value);
[[noreturn]] RBDL_DLLAPI void throwInvalidBodyId(const char* function, const Model& model,
                                                 unsigned int body_id);

/// Checks that a vector argument has `expected` entries.
template <typename Derived>
inline void checkVectorSize(const char* function, const char* argument,
                            const Eigen::MatrixBase<Derived>& v, long expected,
                            const char* expected_what) {
  if (v.cols() != 1 || v.rows() != expected)
    throwSizeMismatch(function, argument, v.rows(), v.cols(), expected, 1, expected_what);
}

[[noreturn]] RBDL_DLLAPI void throwNonFiniteResult(const char* function, const char* result,
                                                   long index, double value);

/// True when every entry of v is finite. A double is infinite or NaN when its
/// 11 exponent bits are all ones, that is when exponent + 1 reaches 0x800.
/// OR-ing exponent + 1 over all entries is one branch-free integer loop
/// (which the compiler vectorizes); only when bit 0x800 is set does a caller
/// search for the offending entry.
template <typename Derived>
inline bool allFiniteEntries(const Eigen::MatrixBase<Derived>& v) {
  if constexpr (std::is_same<typename Derived::Scalar, double>::value) {
    std::uint64_t exponents_plus_one = 0;
    for (Eigen::Index k = 0; k < v.size(); ++k) {
      const double value = v.coeff(k);
      std::uint64_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      exponents_plus_one |= ((bits >> 52) & 0x7ffu) + 1u;
    }
    return !(exponents_plus_one & 0x800u);
  } else {
    for (Eigen::Index k = 0; k < v.size(); ++k)
      if (!std::isfinite(scalarValue(v.coeff(k)))) return false;
    return true;
  }
}

/// Index of the first entry of v that is infinite or NaN, -1 if there is none.
template <typename Derived>
inline Eigen::Index firstNonFiniteEntry(const Eigen::MatrixBase<Derived>& v) {
  if (allFiniteEntries(v)) return -1;
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!std::isfinite(scalarValue(v.coeff(k)))) return k;
  return -1;
}

/// Checks that every entry of a vector argument (a point, ...) is finite.
template <typename Derived>
inline void checkFinite(const char* function, const char* argument,
                        const Eigen::MatrixBase<Derived>& v) {
  const Eigen::Index k = firstNonFiniteEntry(v);
  if (k >= 0) throwNonFinite(function, argument, static_cast<long>(k), scalarValue(v.coeff(k)));
}

/// Checks the size of a vector argument and that all its entries are finite.
template <typename Derived>
inline void checkState(const char* function, const char* argument,
                       const Eigen::MatrixBase<Derived>& v, long expected,
                       const char* expected_what) {
  checkVectorSize(function, argument, v, expected, expected_what);
  checkFinite(function, argument, v);
}

/// Checks that model.gravity is finite (it is a public member, set freely).
inline void checkGravity(const char* function, const Model& model) {
  checkFinite(function, "model.gravity", model.gravity);
}

/// Checks that a result is finite: finite but huge inputs (QDot = 1e200)
/// overflow in the products of the algorithms and would return NaN.
template <typename Derived>
inline void checkResult(const char* function, const char* result,
                        const Eigen::MatrixBase<Derived>& v) {
  const Eigen::Index k = firstNonFiniteEntry(v);
  if (k >= 0) throwNonFiniteResult(function, result, static_cast<long>(k), scalarValue(v.coeff(k)));
}

template <typename Derived>
inline void checkMatrixSize(const char* function, const char* argument,
                            const Eigen::MatrixBase<Derived>& m, long rows, long cols,
                            const char* expected_what) {
  if (m.rows() != rows || m.cols() != cols)
    throwSizeMismatch(function, argument, m.rows(), m.cols(), rows, cols, expected_what);
}

/// Checks that body_id names a movable or fixed body of the model (0 allowed
/// where `allow_root`).
inline void checkBodyId(const char* function, const Model& model, unsigned int body_id,
                        bool allow_root = true) {
  if ((body_id == 0 && allow_root) || model.IsBodyId(body_id)) return;
  throwInvalidBodyId(function, model, body_id);
}

/// Checks that the quaternion of every spherical joint in Q has unit norm
/// (tolerance 1e-6). An exactly all-zero quaternion is accepted: RBDL's
/// programs pass Q = Zero(q_size) and RBDL's rotation formula turns
/// (0, 0, 0, 0) into the identity, which QuaternionToMatrixTpl does too.
template <typename T>
inline void checkQuaternions(const char* function, const Model& model,
                             const Math::VectorNTpl<T>& Q) {
  // Each spherical joint has one w entry after the dof_count others: the loop
  // stops at the last spherical joint (for a floating base, at its second body).
  unsigned int spherical_left = model.q_size - model.dof_count;
  for (unsigned int i = 1; spherical_left > 0 && i < model.mJoints.size(); ++i) {
    if (model.mJoints[i].mJointType != JointTypeSpherical) continue;
    --spherical_left;
    const unsigned int qi = model.mJoints[i].q_index;
    const double x = scalarValue(Q[qi]), y = scalarValue(Q[qi + 1]), z = scalarValue(Q[qi + 2]),
                 w = scalarValue(Q[model.multdof3_w_index[i]]);
    const double norm = std::sqrt(x * x + y * y + z * z + w * w);
    if (x == 0. && y == 0. && z == 0. && w == 0.) continue;
    if (std::fabs(norm - 1.) > 1e-6) {
      std::ostringstream msg;
      msg << function << ": the quaternion of spherical joint " << i << " (body '"
          << model.GetBodyName(i) << "', Q[" << qi << "], Q[" << qi + 1 << "], Q[" << qi + 2
          << "], w = Q[" << model.multdof3_w_index[i] << "]) has norm " << norm
          << ", expected 1 (tolerance 1e-6)";
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
  }
}

/// Checks Q: size q_size, finite, unit quaternions.
template <typename T>
inline void checkQ(const char* function, const Model& model, const Math::VectorNTpl<T>& Q) {
  checkState(function, "Q", Q, model.q_size, "model.q_size");
  checkQuaternions(function, model, Q);
}

template <typename T>
inline void checkQDot(const char* function, const Model& model, const Math::VectorNTpl<T>& v,
                      const char* argument) {
  checkState(function, argument, v, model.qdot_size, "model.qdot_size");
}

/// Checks an external-force vector: one finite spatial force per body.
template <typename T>
inline void checkExternalForces(const char* function, const Model& model,
                                const std::vector<Math::SpatialVectorTpl<T> >* f_ext) {
  if (f_ext == nullptr) return;
  if (f_ext->size() != model.mBodies.size())
    throwSizeMismatch(function, "f_ext", static_cast<long>(f_ext->size()), 1,
                      static_cast<long>(model.mBodies.size()), 1, "model.mBodies.size()");
  for (size_t i = 0; i < f_ext->size(); ++i)
    for (int k = 0; k < 6; ++k) {
      const double value = scalarValue((*f_ext)[i][k]);
      if (!std::isfinite(value))
        throwNonFinite(function, "f_ext", static_cast<long>(6 * i + k), value);
    }
}

/// The movable body a (possibly fixed) body is attached to, and the transform
/// from that movable body's frame to the point's frame.
inline unsigned int movableBodyOf(const Model& model, unsigned int body_id) {
  if (model.IsFixedBodyId(body_id))
    return model.mFixedBodies[body_id - model.fixed_body_discriminator].mMovableParent;
  return body_id;
}

/// A point given in the frame of body_id, expressed in the frame of its movable body.
template <typename T>
inline Math::Vector3Tpl<T> pointInMovableBody(const Model& model, unsigned int body_id,
                                              const Math::Vector3Tpl<T>& point) {
  if (!model.IsFixedBodyId(body_id)) return point;
  const auto& X =
      castScalar<T>(model.mFixedBodies[body_id - model.fixed_body_discriminator].mParentTransform);
  return Math::Vector3Tpl<T>(X.E.transpose() * point + X.r);
}

}  // namespace Internal
}  // namespace RigidBodyDynamics

#endif
