// RBDL 3.3 program including only <rbdl/SpatialAlgebraOperators.h>.
#include <rbdl/SpatialAlgebraOperators.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;

int main() {
  SpatialTransform X =
      Xrot(0.2, Vector3d(1., 0., 0.)) * Xroty(0.1) * Xrotx(0.) * Xtrans(Vector3d(0., 1., 0.));
  X *= Xrotz(0.3);
  SpatialVector m(1., 0., 0., 0., 1., 0.);
  SpatialVector f(0., 1., 0., 0., 0., 1.);
  SpatialRigidBodyInertia I(1., Vector3d(0.1, 0., 0.), 1., 0., 1., 0., 0., 1.);
  SpatialRigidBodyInertia J = I + X.apply(I);
  SpatialMatrix adjoint = X.toMatrixAdjoint();
  SpatialMatrix transpose = X.toMatrixTranspose();
  const double power = m.dot(f), moved = (X.apply(m)).dot(X.applyAdjoint(f));
  Matrix3d cross = VectorCrossMatrix(Vector3d(1., 2., 3.));
  SpatialVector cm = crossm(m, f), cf = crossf(m, f);
  SpatialMatrix cmm = crossm(m), cfm = crossf(m);
  SpatialVector fm = J * m;
  SpatialRigidBodyInertia back = X.applyTranspose(X.apply(I));
  if (std::abs(power - moved) > 1e-12 || (cmm * f - cm).norm() > 1e-12 ||
      (cfm * f - cf).norm() > 1e-12 || (cross * Vector3d(1., 2., 3.)).norm() > 1e-12 ||
      (adjoint * X.toMatrix().transpose() - SpatialMatrix::Identity()).norm() > 1e-12 ||
      (transpose - X.toMatrix().transpose()).norm() > 1e-12 || std::abs(back.m - 1.) > 1e-12 ||
      fm.norm() == 0.)
    return 1;
  std::cout << X << I << "rbdl/SpatialAlgebraOperators.h: ok" << std::endl;
  return 0;
}
