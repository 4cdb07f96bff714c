// RBDL 3.3 program including only <rbdl/rbdl_eigenmath.h>: the fixed-size
// math classes with their element-wise constructors and set().
#include <rbdl/rbdl_eigenmath.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;

int main() {
  Vector3_t v(1., 2., 3.);
  v.set(3., 2., 1.);
  Matrix3_t m(1., 0., 0., 0., 2., 0., 0., 0., 3.);
  Matrix4_t m4;
  m4.set(1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 1., 2., 3., 1.);
  SpatialVector_t sv(0., 0., 1., 1., 0., 0.);
  sv.set(1., 0., 0., 0., 0., 1.);
  SpatialMatrix_t sm;
  sm.set(1., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 1., 0.,
         0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 1.);
  Vector2d v2(1., 2.);
  Vector4d v4(1., 2., 3., 4.);
  VectorNd n = VectorNd::Constant(3, 2.);
  MatrixNd mn = MatrixNd::Identity(3, 3);
  Matrix63 m63 = Matrix63::Zero();
  Matrix43 m43 = Matrix43::Zero();
  const Scalar sum = (m * v).sum() + m4(3, 2) + (sm * sv).sum() + v2.sum() + v4.sum() +
                     (mn * n).sum() + m63.sum() + m43.sum();
  if (sum != 10. + 3. + 2. + 3. + 10. + 6.) return 1;
  std::cout << "rbdl/rbdl_eigenmath.h: ok" << std::endl;
  return 0;
}
