/// @file
/// Eigen-based vector and matrix types of RBDL's Math namespace.
///
/// Every type is a template over the scalar (so the algorithms can run on
/// Eigen::AutoDiffScalar) with RBDL's name as the double instance:
/// SpatialVector_t == SpatialVectorTpl<double>. The classes derive from Eigen
/// matrices and only add RBDL's element-wise constructors and set(...).
#ifndef RBDL_EIGENMATH_H
#define RBDL_EIGENMATH_H

#include <Eigen/Dense>
#include <Eigen/QR>
#include <type_traits>

namespace RigidBodyDynamics {
namespace Math {

/// RBDL's scalar type of the double API.
typedef double Scalar;

/// True if an Eigen expression can have the fixed size of Base (so that, for
/// example, a Vector3d expression never converts to a Matrix3d and overloads
/// on the two stay unambiguous).
template <typename Base, typename OtherDerived>
struct SizeCompatible {
  /// Rows and columns of OtherDerived are those of Base or dynamic.
  static constexpr bool value =
      (int(OtherDerived::RowsAtCompileTime) == int(Base::RowsAtCompileTime) ||
       int(OtherDerived::RowsAtCompileTime) == Eigen::Dynamic) &&
      (int(OtherDerived::ColsAtCompileTime) == int(Base::ColsAtCompileTime) ||
       int(OtherDerived::ColsAtCompileTime) == Eigen::Dynamic);
};

/// Defines the Eigen-forwarding constructors and assignment of a derived type
/// (undefined again at the end of this header).
#define SINEW_EIGEN_DERIVED(Name)                                                              \
  Name() : Base() {}                                                                           \
  template <typename OtherDerived,                                                             \
            typename std::enable_if<SizeCompatible<Base, OtherDerived>::value, int>::type = 0> \
  Name(const Eigen::MatrixBase<OtherDerived>& other) : Base(other) {}                          \
  template <typename OtherDerived>                                                             \
  Name& operator=(const Eigen::MatrixBase<OtherDerived>& other) {                              \
    Base::operator=(other);                                                                    \
    return *this;                                                                              \
  }

/// 2-vector over scalar S (Vector2d for double).
template <typename S>
class Vector2Tpl : public Eigen::Matrix<S, 2, 1> {
 public:
  typedef Eigen::Matrix<S, 2, 1> Base;  ///< The Eigen type it extends.
  SINEW_EIGEN_DERIVED(Vector2Tpl)
  /// The vector (v0, v1).
  Vector2Tpl(const S& v0, const S& v1) { set(v0, v1); }
  /// Assigns (v0, v1).
  void set(const S& v0, const S& v1) { (*this) << v0, v1; }
};

/// 3-vector over scalar S (Vector3d for double).
template <typename S>
class Vector3Tpl : public Eigen::Matrix<S, 3, 1> {
 public:
  typedef Eigen::Matrix<S, 3, 1> Base;  ///< The Eigen type it extends.
  SINEW_EIGEN_DERIVED(Vector3Tpl)
  /// The vector (v0, v1, v2).
  Vector3Tpl(const S& v0, const S& v1, const S& v2) { set(v0, v1, v2); }
  /// Assigns (v0, v1, v2).
  void set(const S& v0, const S& v1, const S& v2) { (*this) << v0, v1, v2; }
};

/// 4-vector over scalar S (Vector4d for double).
template <typename S>
class Vector4Tpl : public Eigen::Matrix<S, 4, 1> {
 public:
  typedef Eigen::Matrix<S, 4, 1> Base;  ///< The Eigen type it extends.
  SINEW_EIGEN_DERIVED(Vector4Tpl)
  /// The vector (v0, v1, v2, v3).
  Vector4Tpl(const S& v0, const S& v1, const S& v2, const S& v3) { set(v0, v1, v2, v3); }
  /// Assigns (v0, v1, v2, v3).
  void set(const S& v0, const S& v1, const S& v2, const S& v3) { (*this) << v0, v1, v2, v3; }
};

/// Spatial (Plücker) vector over scalar S, ordered [angular; linear]: a motion
/// [omega; v] or a force [moment; force] (SpatialVector for double).
template <typename S>
class SpatialVectorTpl : public Eigen::Matrix<S, 6, 1> {
 public:
  typedef Eigen::Matrix<S, 6, 1> Base;  ///< The Eigen type it extends.
  SINEW_EIGEN_DERIVED(SpatialVectorTpl)
  /// The vector (v0, ..., v5): angular part v0..v2, linear part v3..v5.
  SpatialVectorTpl(const S& v0, const S& v1, const S& v2, const S& v3, const S& v4, const S& v5) {
    set(v0, v1, v2, v3, v4, v5);
  }
  /// Assigns (v0, ..., v5).
  void set(const S& v0, const S& v1, const S& v2, const S& v3, const S& v4, const S& v5) {
    (*this) << v0, v1, v2, v3, v4, v5;
  }
};

/// 2x2 matrix over scalar S (Matrix2d for double).
template <typename S>
class Matrix2Tpl : public Eigen::Matrix<S, 2, 2> {
 public:
  typedef Eigen::Matrix<S, 2, 2> Base;  ///< The Eigen type it extends.
  SINEW_EIGEN_DERIVED(Matrix2Tpl)
  /// The matrix from its entries, row by row (m_row_column).
  Matrix2Tpl(const S& m00, const S& m01, const S& m10, const S& m11) { set(m00, m01, m10, m11); }
  /// Assigns the entries, row by row.
  void set(const S& m00, const S& m01, const S& m10, const S& m11) {
    (*this) << m00, m01, m10, m11;
  }
};

/// 3x3 matrix over scalar S (Matrix3d for double).
template <typename S>
class Matrix3Tpl : public Eigen::Matrix<S, 3, 3> {
 public:
  typedef Eigen::Matrix<S, 3, 3> Base;  ///< The Eigen type it extends.
  SINEW_EIGEN_DERIVED(Matrix3Tpl)
  /// The matrix from its entries, row by row (m_row_column).
  Matrix3Tpl(const S& m00, const S& m01, const S& m02, const S& m10, const S& m11, const S& m12,
             const S& m20, const S& m21, const S& m22) {
    set(m00, m01, m02, m10, m11, m12, m20, m21, m22);
  }
  /// Assigns the entries, row by row.
  void set(const S& m00, const S& m01, const S& m02, const S& m10, const S& m11, const S& m12,
           const S& m20, const S& m21, const S& m22) {
    (*this) << m00, m01, m02, m10, m11, m12, m20, m21, m22;
  }
};

/// 4x4 matrix over scalar S (Matrix4d for double).
template <typename S>
class Matrix4Tpl : public Eigen::Matrix<S, 4, 4> {
 public:
  typedef Eigen::Matrix<S, 4, 4> Base;  ///< The Eigen type it extends.
  SINEW_EIGEN_DERIVED(Matrix4Tpl)
  /// The matrix from its entries, row by row (m_row_column).
  Matrix4Tpl(const S& m00, const S& m01, const S& m02, const S& m03, const S& m10, const S& m11,
             const S& m12, const S& m13, const S& m20, const S& m21, const S& m22, const S& m23,
             const S& m30, const S& m31, const S& m32, const S& m33) {
    set(m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33);
  }
  /// Assigns the entries, row by row.
  void set(const S& m00, const S& m01, const S& m02, const S& m03, const S& m10, const S& m11,
           const S& m12, const S& m13, const S& m20, const S& m21, const S& m22, const S& m23,
           const S& m30, const S& m31, const S& m32, const S& m33) {
    (*this) << m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33;
  }
};

/// 6x6 spatial matrix over scalar S, blocks ordered as the spatial vectors
/// [angular; linear] (SpatialMatrix for double).
template <typename S>
class SpatialMatrixTpl : public Eigen::Matrix<S, 6, 6> {
 public:
  typedef Eigen::Matrix<S, 6, 6> Base;  ///< The Eigen type it extends.
  SINEW_EIGEN_DERIVED(SpatialMatrixTpl)
  /// Row-major element-wise constructor (36 values), as RBDL's SpatialMatrix_t.
  SpatialMatrixTpl(const S& m00, const S& m01, const S& m02, const S& m03, const S& m04,
                   const S& m05, const S& m10, const S& m11, const S& m12, const S& m13,
                   const S& m14, const S& m15, const S& m20, const S& m21, const S& m22,
                   const S& m23, const S& m24, const S& m25, const S& m30, const S& m31,
                   const S& m32, const S& m33, const S& m34, const S& m35, const S& m40,
                   const S& m41, const S& m42, const S& m43, const S& m44, const S& m45,
                   const S& m50, const S& m51, const S& m52, const S& m53, const S& m54,
                   const S& m55) {
    set(m00, m01, m02, m03, m04, m05, m10, m11, m12, m13, m14, m15, m20, m21, m22, m23, m24, m25,
        m30, m31, m32, m33, m34, m35, m40, m41, m42, m43, m44, m45, m50, m51, m52, m53, m54, m55);
  }
  /// Assigns the 36 entries, row by row, as RBDL's SpatialMatrix_t::set.
  void set(const S& m00, const S& m01, const S& m02, const S& m03, const S& m04, const S& m05,
           const S& m10, const S& m11, const S& m12, const S& m13, const S& m14, const S& m15,
           const S& m20, const S& m21, const S& m22, const S& m23, const S& m24, const S& m25,
           const S& m30, const S& m31, const S& m32, const S& m33, const S& m34, const S& m35,
           const S& m40, const S& m41, const S& m42, const S& m43, const S& m44, const S& m45,
           const S& m50, const S& m51, const S& m52, const S& m53, const S& m54, const S& m55) {
    (*this) << m00, m01, m02, m03, m04, m05, m10, m11, m12, m13, m14, m15, m20, m21, m22, m23, m24,
        m25, m30, m31, m32, m33, m34, m35, m40, m41, m42, m43, m44, m45, m50, m51, m52, m53, m54,
        m55;
  }
};

#undef SINEW_EIGEN_DERIVED

// RBDL's names for the double instances.
typedef Vector2Tpl<double> Vector2_t;              ///< RBDL's 2-vector class.
typedef Vector3Tpl<double> Vector3_t;              ///< RBDL's 3-vector class.
typedef Vector4Tpl<double> Vector4_t;              ///< RBDL's 4-vector class.
typedef Matrix2Tpl<double> Matrix2_t;              ///< RBDL's 2x2 matrix class.
typedef Matrix3Tpl<double> Matrix3_t;              ///< RBDL's 3x3 matrix class.
typedef Matrix4Tpl<double> Matrix4_t;              ///< RBDL's 4x4 matrix class.
typedef SpatialVectorTpl<double> SpatialVector_t;  ///< RBDL's spatial vector class.
typedef SpatialMatrixTpl<double> SpatialMatrix_t;  ///< RBDL's spatial matrix class.

typedef Vector2_t Vector2d;             ///< 2-vector of doubles.
typedef Vector3_t Vector3d;             ///< 3-vector of doubles (points in m, axes, ...).
typedef Vector4_t Vector4d;             ///< 4-vector of doubles.
typedef Matrix2_t Matrix2d;             ///< 2x2 matrix of doubles.
typedef Matrix3_t Matrix3d;             ///< 3x3 matrix of doubles (rotations, inertias).
typedef Matrix4_t Matrix4d;             ///< 4x4 matrix of doubles.
typedef SpatialVector_t SpatialVector;  ///< Spatial vector [angular; linear] of doubles.
typedef SpatialMatrix_t SpatialMatrix;  ///< 6x6 spatial matrix of doubles.

typedef Eigen::Matrix<double, 6, 3> Matrix63;  ///< 6x3 matrix (motion subspace of 3-DoF joints).
typedef Eigen::Matrix<double, 4, 3> Matrix43;  ///< 4x3 matrix (quaternion rate map).
typedef Eigen::VectorXd VectorNd;              ///< Dynamic-size vector (q, qdot, tau, ...).
typedef Eigen::MatrixXd MatrixNd;              ///< Dynamic-size matrix (H, Jacobians, ...).

/// Dynamic-size vector over a scalar S, used by the templated algorithms.
template <typename S>
using VectorNTpl = Eigen::Matrix<S, Eigen::Dynamic, 1>;
/// Dynamic-size matrix over a scalar S.
template <typename S>
using MatrixNTpl = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
/// 6x3 matrix over a scalar S.
template <typename S>
using Matrix63Tpl = Eigen::Matrix<S, 6, 3>;

}  // namespace Math
}  // namespace RigidBodyDynamics

#endif
