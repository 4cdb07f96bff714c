/// @file
/// Math utilities (RBDL 3.3 rbdl_mathutils.h). Rotation matrices here are
/// coordinate transforms E (parent to child), as everywhere in RBDL.
#ifndef RBDL_MATHUTILS_H
#define RBDL_MATHUTILS_H

#include <cmath>
#include <cstring>
#include <vector>

#include "rbdl/rbdl_math.h"

namespace RigidBodyDynamics {
struct Model;

namespace Math {

/// Dense solvers for ForwardDynamicsLagrangian and the constrained solvers.
enum RBDL_DLLAPI LinearSolver {
  LinearSolverUnknown = 0,
  LinearSolverPartialPivLU,
  LinearSolverColPivHouseholderQR,
  LinearSolverHouseholderQR,
  LinearSolverLLT,
  LinearSolverLast,
};

extern RBDL_DLLAPI Vector3d Vector3dZero;      ///< (0, 0, 0).
extern RBDL_DLLAPI Matrix3d Matrix3dIdentity;  ///< The 3x3 identity.
extern RBDL_DLLAPI Matrix3d Matrix3dZero;      ///< The 3x3 zero matrix.

/// Copies n doubles from ptr.
inline VectorNd VectorFromPtr(unsigned int n, double* ptr) {
  VectorNd result(n);
  for (unsigned int i = 0; i < n; ++i)
    result[i] = ptr[i];
  return result;
}

/// Copies a rows x cols matrix from ptr (row-major unless row_major = false).
inline MatrixNd MatrixFromPtr(unsigned int rows, unsigned int cols, double* ptr,
                              bool row_major = true) {
  MatrixNd result(rows, cols);
  for (unsigned int i = 0; i < rows; ++i)
    for (unsigned int j = 0; j < cols; ++j)
      result(i, j) = row_major ? ptr[i * cols + j] : ptr[i + j * rows];
  return result;
}

/// Solves A x = b by Gaussian elimination with column pivoting. Returns
/// false (and leaves x unspecified) when A is singular.
RBDL_DLLAPI bool LinSolveGaussElimPivot(MatrixNd A, VectorNd b, VectorNd& x);

/// Sets the 3x3 block (row, col) in {0, 1} x {0, 1} of a spatial matrix.
RBDL_DLLAPI void SpatialMatrixSetSubmatrix(SpatialMatrix& dest, unsigned int row, unsigned int col,
                                           const Matrix3d& matrix);

/// True if all entries differ by less than epsilon (prints both to standard
/// error otherwise).
RBDL_DLLAPI bool SpatialMatrixCompareEpsilon(const SpatialMatrix& matrix_a,
                                             const SpatialMatrix& matrix_b, double epsilon);
/// True if all entries differ by less than epsilon (prints both to standard
/// error otherwise).
RBDL_DLLAPI bool SpatialVectorCompareEpsilon(const SpatialVector& vector_a,
                                             const SpatialVector& vector_b, double epsilon);

/// Inertia about the frame origin from the inertia about the centre of mass:
/// I + m [c]x [c]x^T (Steiner).
RBDL_DLLAPI Matrix3d parallel_axis(const Matrix3d& inertia, double mass, const Vector3d& com);

/// Xtrans(displacement) as a 6x6 motion-transform matrix (displacement in m).
RBDL_DLLAPI SpatialMatrix Xtrans_mat(const Vector3d& displacement);
/// Xrotx(xrot) as a 6x6 matrix (xrot in rad).
RBDL_DLLAPI SpatialMatrix Xrotx_mat(const double& xrot);
/// Xroty(yrot) as a 6x6 matrix (yrot in rad).
RBDL_DLLAPI SpatialMatrix Xroty_mat(const double& yrot);
/// Xrotz(zrot) as a 6x6 matrix (zrot in rad).
RBDL_DLLAPI SpatialMatrix Xrotz_mat(const double& zrot);
/// Xrotz(z) Xroty(y) Xrotx(x) Xtrans(d) as a 6x6 matrix, zyx_euler = (z, y, x).
RBDL_DLLAPI SpatialMatrix XtransRotZYXEuler(const Vector3d& displacement,
                                            const Vector3d& zyx_euler);

/// Coordinate rotation E into a frame turned by xrot (rad) about x.
inline Matrix3d rotx(const double& xrot) {
  return RotationAboutAxisTpl<double>(0, xrot);
}
/// Coordinate rotation E into a frame turned by yrot (rad) about y.
inline Matrix3d roty(const double& yrot) {
  return RotationAboutAxisTpl<double>(1, yrot);
}
/// Coordinate rotation E into a frame turned by zrot (rad) about z.
inline Matrix3d rotz(const double& zrot) {
  return RotationAboutAxisTpl<double>(2, zrot);
}

/// Time derivative of rotx(x) for the angle rate xdot (rad/s).
inline Matrix3d rotxdot(const double& x, const double& xdot) {
  const double s = std::sin(x), c = std::cos(x);
  return Matrix3d(0., 0., 0., 0., -s * xdot, c * xdot, 0., -c * xdot, -s * xdot);
}
/// Time derivative of roty(y) for the angle rate ydot (rad/s).
inline Matrix3d rotydot(const double& y, const double& ydot) {
  const double s = std::sin(y), c = std::cos(y);
  return Matrix3d(-s * ydot, 0., -c * ydot, 0., 0., 0., c * ydot, 0., -s * ydot);
}
/// Time derivative of rotz(z) for the angle rate zdot (rad/s).
inline Matrix3d rotzdot(const double& z, const double& zdot) {
  const double s = std::sin(z), c = std::cos(z);
  return Matrix3d(-s * zdot, c * zdot, 0., -c * zdot, -s * zdot, 0., 0., 0., 0.);
}

/// Body-frame angular velocity of ZYX Euler angles zyx_angles with rates zyx_angle_rates.
inline Vector3d angular_velocity_from_angle_rates(const Vector3d& zyx_angles,
                                                  const Vector3d& zyx_angle_rates) {
  const double sy = std::sin(zyx_angles[1]), cy = std::cos(zyx_angles[1]);
  const double sx = std::sin(zyx_angles[2]), cx = std::cos(zyx_angles[2]);
  return Vector3d(zyx_angle_rates[2] - sy * zyx_angle_rates[0],
                  cx * zyx_angle_rates[1] + sx * cy * zyx_angle_rates[0],
                  -sx * zyx_angle_rates[1] + cx * cy * zyx_angle_rates[0]);
}

/// Base-frame angular velocity of ZYX Euler angles with rates zyx_rates.
inline Vector3d global_angular_velocity_from_rates(const Vector3d& zyx_angles,
                                                   const Vector3d& zyx_rates) {
  const Matrix3d RzT = rotz(zyx_angles[0]).transpose();
  const Matrix3d RyT = roty(zyx_angles[1]).transpose();
  return Vector3d(Vector3d(0., 0., zyx_rates[0]) + RzT * Vector3d(0., zyx_rates[1], 0.) +
                  RzT * RyT * Vector3d(zyx_rates[2], 0., 0.));
}

/// Body-frame angular acceleration of ZYX Euler angles.
inline Vector3d angular_acceleration_from_angle_rates(const Vector3d& zyx_angles,
                                                      const Vector3d& zyx_angle_rates,
                                                      const Vector3d& zyx_angle_rates_dot) {
  const double sy = std::sin(zyx_angles[1]), cy = std::cos(zyx_angles[1]);
  const double sx = std::sin(zyx_angles[2]), cx = std::cos(zyx_angles[2]);
  const double xdot = zyx_angle_rates[2], ydot = zyx_angle_rates[1], zdot = zyx_angle_rates[0];
  const double xddot = zyx_angle_rates_dot[2], yddot = zyx_angle_rates_dot[1],
               zddot = zyx_angle_rates_dot[0];
  return Vector3d(xddot - (cy * ydot * zdot + sy * zddot),
                  -sx * xdot * ydot + cx * yddot - sx * sy * ydot * zdot + cx * cy * xdot * zdot +
                      sx * cy * zddot,
                  -cx * xdot * ydot - sx * yddot - cx * sy * ydot * zdot - sx * cy * xdot * zdot +
                      cx * cy * zddot);
}

/// In-place L^T L factorisation of the joint-space inertia matrix H
/// (Featherstone Table 6.3), using the model's expanded parent array.
RBDL_DLLAPI void SparseFactorizeLTL(const Model& model, Math::MatrixNd& H);
/// RBDL 3.3 declares this and the next two without the vector they multiply
/// and never implemented them; they throw RBDLMissingImplementationError. Use
/// the overloads with x below.
RBDL_DLLAPI void SparseMultiplyHx(Model& model, Math::MatrixNd& L);
/// Throws RBDLMissingImplementationError (see the overload with x).
RBDL_DLLAPI void SparseMultiplyLx(Model& model, Math::MatrixNd& L);
/// Throws RBDLMissingImplementationError (see the overload with x).
RBDL_DLLAPI void SparseMultiplyLTx(Model& model, Math::MatrixNd& L);
/// x <- H x = L^T L x, with L from SparseFactorizeLTL.
RBDL_DLLAPI void SparseMultiplyHx(const Model& model, const Math::MatrixNd& L, Math::VectorNd& x);
/// x <- L x.
RBDL_DLLAPI void SparseMultiplyLx(const Model& model, const Math::MatrixNd& L, Math::VectorNd& x);
/// x <- L^T x.
RBDL_DLLAPI void SparseMultiplyLTx(const Model& model, const Math::MatrixNd& L, Math::VectorNd& x);
/// Solves L x = b in place (x holds b on entry).
RBDL_DLLAPI void SparseSolveLx(const Model& model, const Math::MatrixNd& L, Math::VectorNd& x);
/// Solves L^T x = b in place.
RBDL_DLLAPI void SparseSolveLTx(const Model& model, const Math::MatrixNd& L, Math::VectorNd& x);

}  // namespace Math

namespace Internal {

/// The parent DoF of DoF k (both 0-based) in the 1-based expanded parent array
/// lambda_q of Featherstone section 6.5; -1 for a DoF without a parent.
inline int parentDoF(const std::vector<unsigned int>& lambda_q, int k) {
  return static_cast<int>(lambda_q[static_cast<size_t>(k) + 1]) - 1;
}

/// Calls visit(first, last) for the runs [first, last] of DoFs on the path
/// from DoF `from` to the root, `from`'s run first; from = -1 visits none.
/// chain_start is Model::dof_chain_start.
template <typename Visit>
inline void forEachRunToRoot(const std::vector<unsigned int>& lambda_q,
                             const std::vector<int>& chain_start, int from, Visit&& visit) {
  for (int last = from; last >= 0; last = parentDoF(lambda_q, chain_start[last]))
    visit(chain_start[last], last);
}

/// The factorisation H = L^T L of SparseFactorizeLTL (Featherstone Table 6.3)
/// in transposed storage, where each update is a contiguous column operation:
/// reads the upper triangle of the symmetric positive-definite H (qdot_size
/// square) and overwrites it with L^T, column k holding row k of L. Entries of
/// the upper triangle between DoFs that are not ancestor and descendant must
/// be zero, as CompositeRigidBodyAlgorithm leaves them in a zeroed H; the
/// strict lower triangle is not used. Throws RBDLInvalidParameterError,
/// prefixed with `function`, naming the first pivot that is not positive.
RBDL_DLLAPI void factorizeLTLTransposed(const char* function, const Model& model,
                                        Math::MatrixNd& H);

}  // namespace Internal

}  // namespace RigidBodyDynamics

#endif
