// RBDL 3.3 program including only
// <rbdl/addons/geometry/SmoothSegmentedFunction.h>.
#include <rbdl/addons/geometry/SmoothSegmentedFunction.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;
using namespace RigidBodyDynamics::Addons::Geometry;

int main() {
  // A straight line from (0, 0) to (1, 2) as one quintic Bezier section.
  MatrixNd mX(6, 1), mY(6, 1);
  for (int i = 0; i < 6; ++i) {
    mX(i, 0) = i / 5.;
    mY(i, 0) = 2. * i / 5.;
  }
  SmoothSegmentedFunction line(mX, mY, 0., 1., 0., 2., 2., 2., "line");
  SmoothSegmentedFunction moved;
  moved.updSmoothSegmentedFunction(mX, mY, 0., 1., 0., 2., 2., 2., "moved");
  moved.shift(1., 0.);
  moved.scale(1., 3.);
  moved.setName("shifted");
  VectorNd domain = line.getCurveDomain();
  // One row of six control points per section, as RBDL returns them.
  MatrixNd xPoints, yPoints;
  line.getXControlPoints(xPoints);
  line.getYControlPoints(yPoints);
  const double inverse = line.calcInverseValue(1., 0.3);
  // Linear extrapolation beyond the domain, as RBDL's.
  if (std::abs(line.calcValue(0.5) - 1.) > 1e-12 ||
      std::abs(line.calcDerivative(0.5, 1) - 2.) > 1e-9 ||
      std::abs(line.calcValue(2.) - 4.) > 1e-12 || std::abs(moved.calcValue(1.5) - 3.) > 1e-12 ||
      domain.size() != 2 || domain[1] != 1. || std::abs(inverse - 0.5) > 1e-9 ||
      moved.getName() != "shifted" || xPoints.rows() != 1 || xPoints.cols() != 6 ||
      yPoints(0, 5) != 2.)
    return 1;
  std::cout << "rbdl/addons/geometry/SmoothSegmentedFunction.h: ok" << std::endl;
  return 0;
}
