// Sinew: math utilities.
#include "rbdl/rbdl_mathutils.h"

#include <iostream>
#include <limits>
#include <sstream>

#include "rbdl/Model.h"
#include "rbdl/rbdl_errors.h"

namespace RigidBodyDynamics {
namespace Math {

Vector3d Vector3dZero(0., 0., 0.);
Matrix3d Matrix3dIdentity(1., 0., 0., 0., 1., 0., 0., 0., 1.);
Matrix3d Matrix3dZero(0., 0., 0., 0., 0., 0., 0., 0., 0.);

bool LinSolveGaussElimPivot(MatrixNd A, VectorNd b, VectorNd& x) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || b.size() != n)
    throw Errors::RBDLSizeMismatchError("LinSolveGaussElimPivot: A must be square and match b");
  x = VectorNd::Zero(n);
  std::vector<Eigen::Index> pivot(n);
  for (Eigen::Index i = 0; i < n; ++i)
    pivot[i] = i;
  for (Eigen::Index j = 0; j < n; ++j) {
    // Column pivoting: the largest remaining entry of row j.
    Eigen::Index pi = j;
    double pv = std::fabs(A(j, j));
    for (Eigen::Index k = j + 1; k < n; ++k)
      if (std::fabs(A(j, k)) > pv) pv = std::fabs(A(j, k)), pi = k;
    if (!(pv > std::numeric_limits<double>::min())) return false;
    A.col(j).swap(A.col(pi));
    std::swap(pivot[j], pivot[pi]);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      const double factor = A(i, j) / A(j, j);
      A.row(i) -= factor * A.row(j);
      b[i] -= factor * b[j];
    }
  }
  VectorNd y(n);
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    double value = b[i];
    for (Eigen::Index j = i + 1; j < n; ++j)
      value -= A(i, j) * y[j];
    y[i] = value / A(i, i);
  }
  for (Eigen::Index i = 0; i < n; ++i)
    x[pivot[i]] = y[i];
  return true;
}

void SpatialMatrixSetSubmatrix(SpatialMatrix& dest, unsigned int row, unsigned int col,
                               const Matrix3d& matrix) {
  if (row > 1 || col > 1)
    throw Errors::RBDLInvalidParameterError(
        "SpatialMatrixSetSubmatrix: row and col must be 0 or 1");
  dest.block<3, 3>(row * 3, col * 3) = matrix;
}

bool SpatialMatrixCompareEpsilon(const SpatialMatrix& matrix_a, const SpatialMatrix& matrix_b,
                                 double epsilon) {
  if (((matrix_a - matrix_b).cwiseAbs().array() < epsilon).all()) return true;
  std::cerr << "Expected:" << std::endl
            << matrix_a << std::endl
            << "but was" << std::endl
            << matrix_b << std::endl;
  return false;
}

bool SpatialVectorCompareEpsilon(const SpatialVector& vector_a, const SpatialVector& vector_b,
                                 double epsilon) {
  if (((vector_a - vector_b).cwiseAbs().array() < epsilon).all()) return true;
  std::cerr << "Expected:" << std::endl
            << vector_a << std::endl
            << "but was" << std::endl
            << vector_b << std::endl;
  return false;
}

Matrix3d parallel_axis(const Matrix3d& inertia, double mass, const Vector3d& com) {
  const Matrix3d com_cross = VectorCrossMatrix(com);
  return inertia + mass * com_cross * com_cross.transpose();
}

SpatialMatrix Xtrans_mat(const Vector3d& r) {
  SpatialMatrix X = SpatialMatrix::Identity();
  X.block<3, 3>(3, 0) = -VectorCrossMatrix(r);
  return X;
}

namespace {
SpatialMatrix blockDiagonal(const Matrix3d& E) {
  SpatialMatrix X = SpatialMatrix::Zero();
  X.block<3, 3>(0, 0) = E;
  X.block<3, 3>(3, 3) = E;
  return X;
}
}  // namespace

SpatialMatrix Xrotx_mat(const double& xrot) {
  return blockDiagonal(rotx(xrot));
}
SpatialMatrix Xroty_mat(const double& yrot) {
  return blockDiagonal(roty(yrot));
}
SpatialMatrix Xrotz_mat(const double& zrot) {
  return blockDiagonal(rotz(zrot));
}

SpatialMatrix XtransRotZYXEuler(const Vector3d& displacement, const Vector3d& zyx_euler) {
  return Xrotz_mat(zyx_euler[0]) * Xroty_mat(zyx_euler[1]) * Xrotx_mat(zyx_euler[2]) *
         Xtrans_mat(displacement);
}

namespace {
void checkSquare(const char* function, const Model& model, const MatrixNd& H) {
  if (H.rows() != model.qdot_size || H.cols() != model.qdot_size) {
    std::ostringstream msg;
    msg << function << ": matrix has size " << H.rows() << " x " << H.cols() << ", expected "
        << model.qdot_size << " x " << model.qdot_size << " (model.qdot_size)";
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
}
void checkVector(const char* function, const Model& model, const VectorNd& x) {
  if (x.size() != model.qdot_size) {
    std::ostringstream msg;
    msg << function << ": vector has " << x.size() << " entries, expected " << model.qdot_size
        << " (model.qdot_size)";
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
}
}  // namespace

}  // namespace Math

namespace Internal {

using Math::MatrixNd;

namespace {
/// ", the DoF of body i ('name')" for the body whose joint moves DoF k.
std::string describeDoF(const Model& model, int k) {
  for (unsigned int i = 1; i < model.mJoints.size(); ++i) {
    const Joint& joint = model.mJoints[i];
    if (joint.mDoFCount == 0 || k < static_cast<int>(joint.q_index) ||
        k >= static_cast<int>(joint.q_index + joint.mDoFCount))
      continue;
    const std::string name = model.GetBodyName(i);
    return ", the DoF of body " + std::to_string(i) + (name.empty() ? "" : " ('" + name + "')");
  }
  return std::string();
}
}  // namespace

// Featherstone Table 6.3 with k's row of L in column k: for each ancestor i
// of k, H_ij -= L_ki L_kj over the ancestors j of i. The update runs over all
// j <= i, where L_kj is zero off k's ancestors, so it is one contiguous loop.
void factorizeLTLTransposed(const char* function, const Model& model, MatrixNd& H) {
  const int n = static_cast<int>(model.qdot_size);
  double* const L_T = H.data();
  for (int k = n - 1; k >= 0; --k) {
    double* const row_k = L_T + static_cast<ptrdiff_t>(k) * n;
    if (!(row_k[k] > 0.)) {
      std::ostringstream msg;
      msg << function << ": H is not positive definite: pivot " << k << " is " << row_k[k]
          << describeDoF(model, k) << " (a mass-less subtree?)";
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
    row_k[k] = std::sqrt(row_k[k]);
    const double inverse_pivot = 1. / row_k[k];
    for (int j = 0; j < k; ++j)
      row_k[j] *= inverse_pivot;
    forEachRunToRoot(model.lambda_q, model.dof_chain_start, parentDoF(model.lambda_q, k),
                     [&](int first, int last) {
                       for (int i = last; i >= first; --i) {
                         double* const row_i = L_T + static_cast<ptrdiff_t>(i) * n;
                         const double L_ki = row_k[i];
                         for (int j = 0; j <= i; ++j)
                           row_i[j] -= L_ki * row_k[j];
                       }
                     });
  }
}

}  // namespace Internal

namespace Math {

// Featherstone Table 6.3 on the ancestor entries of H's lower triangle, the
// only ones RBDL reads, through the transposed-storage factorisation.
void SparseFactorizeLTL(const Model& model, MatrixNd& H) {
  checkSquare("SparseFactorizeLTL", model, H);
  const int n = static_cast<int>(model.qdot_size);
  H.triangularView<Eigen::StrictlyUpper>().setZero();
  for (int k = 0; k < n; ++k)
    for (int i = Internal::parentDoF(model.lambda_q, k); i >= 0;
         i = Internal::parentDoF(model.lambda_q, i))
      H(i, k) = H(k, i);
  H.triangularView<Eigen::StrictlyLower>().setZero();
  Internal::factorizeLTLTransposed("SparseFactorizeLTL", model, H);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < k; ++j)
      H(k, j) = H(j, k), H(j, k) = 0.;
}

void SparseMultiplyHx(Model&, MatrixNd&) {
  throw Errors::RBDLMissingImplementationError(
      "SparseMultiplyHx(Model&, MatrixNd&): RBDL 3.3 declares it without the vector to "
      "multiply; use SparseMultiplyHx(model, L, x)");
}
void SparseMultiplyLx(Model&, MatrixNd&) {
  throw Errors::RBDLMissingImplementationError(
      "SparseMultiplyLx(Model&, MatrixNd&): RBDL 3.3 declares it without the vector to "
      "multiply; use SparseMultiplyLx(model, L, x)");
}
void SparseMultiplyLTx(Model&, MatrixNd&) {
  throw Errors::RBDLMissingImplementationError(
      "SparseMultiplyLTx(Model&, MatrixNd&): RBDL 3.3 declares it without the vector to "
      "multiply; use SparseMultiplyLTx(model, L, x)");
}

// L is lower triangular with the sparsity of lambda_q: row i has entries in
// the columns of i's ancestors (Featherstone section 6.5).
void SparseMultiplyLx(const Model& model, const MatrixNd& L, VectorNd& x) {
  checkSquare("SparseMultiplyLx", model, L);
  checkVector("SparseMultiplyLx", model, x);
  for (unsigned int i = model.qdot_size; i > 0; --i) {
    double value = L(i - 1, i - 1) * x[i - 1];
    for (unsigned int j = model.lambda_q[i]; j != 0; j = model.lambda_q[j])
      value += L(i - 1, j - 1) * x[j - 1];
    x[i - 1] = value;
  }
}

void SparseMultiplyLTx(const Model& model, const MatrixNd& L, VectorNd& x) {
  checkSquare("SparseMultiplyLTx", model, L);
  checkVector("SparseMultiplyLTx", model, x);
  // Ancestors have smaller indices, so x[i - 1] still holds its input here.
  for (unsigned int i = 1; i <= model.qdot_size; ++i) {
    const double xi = x[i - 1];
    x[i - 1] = L(i - 1, i - 1) * xi;
    for (unsigned int j = model.lambda_q[i]; j != 0; j = model.lambda_q[j])
      x[j - 1] += L(i - 1, j - 1) * xi;
  }
}

void SparseMultiplyHx(const Model& model, const MatrixNd& L, VectorNd& x) {
  SparseMultiplyLx(model, L, x);
  SparseMultiplyLTx(model, L, x);
}

void SparseSolveLx(const Model& model, const MatrixNd& L, VectorNd& x) {
  checkSquare("SparseSolveLx", model, L);
  checkVector("SparseSolveLx", model, x);
  for (unsigned int i = 1; i <= model.qdot_size; ++i) {
    for (unsigned int j = model.lambda_q[i]; j != 0; j = model.lambda_q[j])
      x[i - 1] -= L(i - 1, j - 1) * x[j - 1];
    x[i - 1] /= L(i - 1, i - 1);
  }
}

void SparseSolveLTx(const Model& model, const MatrixNd& L, VectorNd& x) {
  checkSquare("SparseSolveLTx", model, L);
  checkVector("SparseSolveLTx", model, x);
  for (unsigned int i = model.qdot_size; i > 0; --i) {
    x[i - 1] /= L(i - 1, i - 1);
    for (unsigned int j = model.lambda_q[i]; j != 0; j = model.lambda_q[j])
      x[j - 1] -= L(i - 1, j - 1) * x[i - 1];
  }
}

}  // namespace Math
}  // namespace RigidBodyDynamics
