// RBDL 3.3 program including only <rbdl/rbdl_mathutils.h>.
#include <rbdl/rbdl_mathutils.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;

int main() {
  LinearSolver solver = LinearSolverColPivHouseholderQR;
  MatrixNd A(2, 2);
  A << 2., 1., 1., 3.;
  VectorNd b(2), x(2);
  b << 3., 4.;
  LinSolveGaussElimPivot(A, b, x);
  SpatialMatrix S = SpatialMatrix::Zero();
  SpatialMatrixSetSubmatrix(S, 0, 0, Matrix3dIdentity);
  SpatialMatrix X = Xrotz_mat(0.3) * Xroty_mat(0.2) * Xrotx_mat(0.1) * Xtrans_mat(Vector3dZero);
  SpatialMatrix Y = XtransRotZYXEuler(Vector3d(0., 0., 0.), Vector3d(0.3, 0.2, 0.1));
  Matrix3d I = parallel_axis(Matrix3dZero, 2., Vector3d(1., 0., 0.));
  Matrix3d R =
      rotx(0.1) * roty(0.2) * rotz(0.3) + rotxdot(0.1, 1.) + rotydot(0.2, 1.) + rotzdot(0.3, 1.);
  Vector3d w = angular_velocity_from_angle_rates(Vector3d(0.3, 0.2, 0.1), Vector3d(1., 0., 0.));
  Vector3d wg = global_angular_velocity_from_rates(Vector3d(0.3, 0.2, 0.1), Vector3d(1., 0., 0.));
  Vector3d dw = angular_acceleration_from_angle_rates(Vector3d(0.3, 0.2, 0.1), Vector3d(1., 0., 0.),
                                                      Vector3d(0., 0., 0.));
  double data[2] = {1., 2.};
  VectorNd fromPtr = VectorFromPtr(2, data);
  MatrixNd matFromPtr = MatrixFromPtr(1, 2, data);
  if (solver != LinearSolverColPivHouseholderQR || (A * x - b).norm() > 1e-12 ||
      !SpatialMatrixCompareEpsilon(X, Y, 1e-12) ||
      !SpatialVectorCompareEpsilon(SpatialVector(S.col(0)), SpatialVector(1., 0., 0., 0., 0., 0.),
                                   1e-12) ||
      I(1, 1) != 2. || R.norm() == 0. || std::abs(w.norm() - 1.) > 1e-12 ||
      std::abs(wg.norm() - 1.) > 1e-12 || dw.norm() > 1e-12 || fromPtr[1] != 2. ||
      matFromPtr(0, 1) != 2.)
    return 1;
  std::cout << "rbdl/rbdl_mathutils.h: ok" << std::endl;
  return 0;
}
