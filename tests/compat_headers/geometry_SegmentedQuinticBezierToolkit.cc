// RBDL 3.3 program including only
// <rbdl/addons/geometry/SegmentedQuinticBezierToolkit.h>.
#include <rbdl/addons/geometry/SegmentedQuinticBezierToolkit.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;
using namespace RigidBodyDynamics::Addons::Geometry;

int main() {
  const double c = SegmentedQuinticBezierToolkit::scaleCurviness(0.5);
  MatrixNd p = SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints(0., 0., 0., 1.,
                                                                                   1., 2., c);
  VectorNd xPts = p.col(0), yPts = p.col(1);
  const double x = SegmentedQuinticBezierToolkit::calcQuinticBezierCurveVal(0.25, xPts);
  const double u = SegmentedQuinticBezierToolkit::calcU(x, xPts, 1e-12, 20);
  const double dxdu = SegmentedQuinticBezierToolkit::calcQuinticBezierCurveDerivU(u, xPts, 1);
  const double dydx =
      SegmentedQuinticBezierToolkit::calcQuinticBezierCurveDerivDYDX(1., xPts, yPts, 1);
  MatrixNd mX(6, 1);
  mX.col(0) = xPts;
  const int index = SegmentedQuinticBezierToolkit::calcIndex(x, mX);
  // 0.1 + 0.8 c; the corner's end slope is the 2 asked for.
  if (std::abs(c - 0.5) > 1e-12 || std::abs(u - 0.25) > 1e-9 || dxdu <= 0. ||
      std::abs(dydx - 2.) > 1e-9 || index != 0)
    return 1;
  std::cout << "rbdl/addons/geometry/SegmentedQuinticBezierToolkit.h: ok" << std::endl;
  return 0;
}
