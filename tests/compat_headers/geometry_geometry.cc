// RBDL 3.3 program including only <rbdl/addons/geometry/geometry.h>, the
// geometry add-on's umbrella header.
#include <rbdl/addons/geometry/geometry.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;
using namespace RigidBodyDynamics::Addons::Geometry;

int main() {
  MatrixNd p = SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints(
      0., 0., 1., 1., 1., 1., SegmentedQuinticBezierToolkit::scaleCurviness(0.));
  MatrixNd mX = p.col(0), mY = p.col(1);
  SmoothSegmentedFunction identity(mX, mY, 0., 1., 0., 1., 1., 1., "identity");
  const Function_<double>& f = identity;
  if (std::abs(f.calcValue(VectorNd::Constant(1, 0.3)) - 0.3) > 1e-9) return 1;
  std::cout << "rbdl/addons/geometry/geometry.h: ok" << std::endl;
  return 0;
}
