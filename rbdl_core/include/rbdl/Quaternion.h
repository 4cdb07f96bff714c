/// @file
/// Unit quaternions (RBDL 3.3 Quaternion.h). Storage is (x, y, z, w).
/// A quaternion describes the orientation of a body frame in its parent;
/// toMatrix() returns the coordinate transform E (parent to body), the
/// transpose of the active rotation, as RBDL does.
#ifndef RBDL_QUATERNION_H
#define RBDL_QUATERNION_H

#include <cmath>

#include "rbdl/rbdl_eigenmath.h"

namespace RigidBodyDynamics {
namespace Math {

/// Coordinate transform E (parent to body) of the unit quaternion (x, y, z, w).
template <typename S>
inline Eigen::Matrix<S, 3, 3> QuaternionToMatrixTpl(const S& x, const S& y, const S& z,
                                                    const S& w) {
  Eigen::Matrix<S, 3, 3> E;
  E << S(1) - S(2) * y * y - S(2) * z * z, S(2) * x * y + S(2) * w * z, S(2) * x * z - S(2) * w * y,
      S(2) * x * y - S(2) * w * z, S(1) - S(2) * x * x - S(2) * z * z, S(2) * y * z + S(2) * w * x,
      S(2) * x * z + S(2) * w * y, S(2) * y * z - S(2) * w * x, S(1) - S(2) * x * x - S(2) * y * y;
  return E;
}

/// Quaternion stored as (x, y, z, w) = (axis sin(angle / 2), cos(angle / 2)):
/// the orientation of a body frame relative to its parent.
class Quaternion : public Vector4d {
 public:
  /// The identity (0, 0, 0, 1).
  Quaternion() : Vector4d(0., 0., 0., 1.) {}
  /// From the 4-vector (x, y, z, w).
  Quaternion(const Vector4d& vec4) : Vector4d(vec4) {}
  /// From the components x, y, z (vector part) and w (scalar part).
  Quaternion(double x, double y, double z, double w) : Vector4d(x, y, z, w) {}
  /// From any Eigen expression with four entries (x, y, z, w).
  template <typename OtherDerived>
  Quaternion(const Eigen::MatrixBase<OtherDerived>& other) : Vector4d(other) {}

  /// Every component multiplied by s (not normalised).
  Quaternion operator*(const double& s) const {
    return Quaternion((*this)[0] * s, (*this)[1] * s, (*this)[2] * s, (*this)[3] * s);
  }

  /// Hamilton product this * q: the rotation q followed by this (active view).
  Quaternion operator*(const Quaternion& q) const {
    const double x1 = (*this)[0], y1 = (*this)[1], z1 = (*this)[2], w1 = (*this)[3];
    const double x2 = q[0], y2 = q[1], z2 = q[2], w2 = q[3];
    return Quaternion(w1 * x2 + w2 * x1 + y1 * z2 - z1 * y2, w1 * y2 + w2 * y1 + z1 * x2 - x1 * z2,
                      w1 * z2 + w2 * z1 + x1 * y2 - y1 * x2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2);
  }
  /// this = this * q.
  Quaternion& operator*=(const Quaternion& q) {
    *this = (*this) * q;
    return *this;
  }

  /// Rotation of angle_deg degrees about (x, y, z), as glRotate.
  static Quaternion fromGLRotate(double angle, double x, double y, double z) {
    const double st = std::sin(angle * M_PI / 360.);
    return Quaternion(st * x, st * y, st * z, std::cos(angle * M_PI / 360.));
  }

  /// Spherical linear interpolation from this (alpha = 0) to quat (alpha = 1).
  Quaternion slerp(double alpha, const Quaternion& quat) const {
    double d = this->dot(quat);
    Quaternion target = quat;
    if (d < 0.) {
      d = -d;
      target = quat * -1.;
    }
    if (d > 1.) d = 1.;
    const double theta = std::acos(d);
    if (theta == 0. || std::isnan(theta)) return *this;
    const double st = std::sin(theta);
    return Quaternion((*this) * (std::sin((1. - alpha) * theta) / st) +
                      target * (std::sin(alpha * theta) / st));
  }

  /// Rotation of angle_rad about axis (normalised here).
  static Quaternion fromAxisAngle(const Vector3d& axis, double angle_rad) {
    const double d = axis.norm();
    const double s2 = std::sin(angle_rad * 0.5) / d;
    return Quaternion(axis[0] * s2, axis[1] * s2, axis[2] * s2, std::cos(angle_rad * 0.5));
  }

  /// Quaternion of a coordinate transform E (inverse of toMatrix), with w >= 0.
  static Quaternion fromMatrix(const Matrix3d& mat) {
    // Shepperd's method: divide by the largest of the four candidates.
    const double tr = mat.trace();
    double x, y, z, w;
    if (tr > mat(0, 0) && tr > mat(1, 1) && tr > mat(2, 2)) {
      w = 0.5 * std::sqrt(1. + tr);
      x = (mat(1, 2) - mat(2, 1)) / (4. * w);
      y = (mat(2, 0) - mat(0, 2)) / (4. * w);
      z = (mat(0, 1) - mat(1, 0)) / (4. * w);
    } else if (mat(0, 0) >= mat(1, 1) && mat(0, 0) >= mat(2, 2)) {
      x = 0.5 * std::sqrt(1. + 2. * mat(0, 0) - tr);
      w = (mat(1, 2) - mat(2, 1)) / (4. * x);
      y = (mat(0, 1) + mat(1, 0)) / (4. * x);
      z = (mat(0, 2) + mat(2, 0)) / (4. * x);
    } else if (mat(1, 1) >= mat(2, 2)) {
      y = 0.5 * std::sqrt(1. + 2. * mat(1, 1) - tr);
      w = (mat(2, 0) - mat(0, 2)) / (4. * y);
      x = (mat(0, 1) + mat(1, 0)) / (4. * y);
      z = (mat(1, 2) + mat(2, 1)) / (4. * y);
    } else {
      z = 0.5 * std::sqrt(1. + 2. * mat(2, 2) - tr);
      w = (mat(0, 1) - mat(1, 0)) / (4. * z);
      x = (mat(0, 2) + mat(2, 0)) / (4. * z);
      y = (mat(1, 2) + mat(2, 1)) / (4. * z);
    }
    if (w < 0.) return Quaternion(-x, -y, -z, -w);
    return Quaternion(x, y, z, w);
  }

  /// Same orientation as an EulerZYX joint with q = zyx_angles (rad).
  static Quaternion fromZYXAngles(const Vector3d& zyx_angles) {
    return fromAxisAngle(Vector3d(0., 0., 1.), zyx_angles[0]) *
           fromAxisAngle(Vector3d(0., 1., 0.), zyx_angles[1]) *
           fromAxisAngle(Vector3d(1., 0., 0.), zyx_angles[2]);
  }
  /// Same orientation as an EulerYXZ joint with q = yxz_angles (rad).
  static Quaternion fromYXZAngles(const Vector3d& yxz_angles) {
    return fromAxisAngle(Vector3d(0., 1., 0.), yxz_angles[0]) *
           fromAxisAngle(Vector3d(1., 0., 0.), yxz_angles[1]) *
           fromAxisAngle(Vector3d(0., 0., 1.), yxz_angles[2]);
  }
  /// RBDL's definition: Az(xyz[2]) * Ay(xyz[1]) * Ax(xyz[0]), whose
  /// toMatrix() is rotx(xyz[0]) roty(xyz[1]) rotz(xyz[2]).
  static Quaternion fromXYZAngles(const Vector3d& xyz_angles) {
    return fromAxisAngle(Vector3d(0., 0., 1.), xyz_angles[2]) *
           fromAxisAngle(Vector3d(0., 1., 0.), xyz_angles[1]) *
           fromAxisAngle(Vector3d(1., 0., 0.), xyz_angles[0]);
  }

  /// The coordinate transform E (parent to body).
  Matrix3d toMatrix() const {
    return QuaternionToMatrixTpl<double>((*this)[0], (*this)[1], (*this)[2], (*this)[3]);
  }

  /// (-x, -y, -z, w): the inverse rotation of a unit quaternion.
  Quaternion conjugate() const {
    return Quaternion(-(*this)[0], -(*this)[1], -(*this)[2], (*this)[3]);
  }

  /// Integrates a constant angular velocity omega (rad/s, parent frame) over dt (s).
  Quaternion timeStep(const Vector3d& omega, double dt) {
    const double omega_norm = omega.norm();
    if (omega_norm == 0.) return *this;
    return fromAxisAngle(omega / omega_norm, dt * omega_norm) * (*this);
  }

  /// E * vec: expresses a parent-frame vector in body coordinates.
  Vector3d rotate(const Vector3d& vec) const {
    const Quaternion vquat(vec[0], vec[1], vec[2], 0.);
    const Quaternion res = conjugate() * vquat * (*this);
    return Vector3d(res[0], res[1], res[2]);
  }

  /// Quaternion rate for the angular velocity omega (rad/s) in body coordinates.
  Vector4d omegaToQDot(const Vector3d& omega) const {
    const double x = (*this)[0], y = (*this)[1], z = (*this)[2], w = (*this)[3];
    Matrix43 m;
    m << w, -z, y, z, w, -x, -y, x, w, -x, -y, -z;
    return Vector4d(0.5 * m * omega);
  }
};

}  // namespace Math
}  // namespace RigidBodyDynamics

#endif
