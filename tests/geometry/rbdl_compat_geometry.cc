// An RBDL 3.3-style program using the geometry add-on's headers as RBDL
// declares them (geometry.h, Function.h, SegmentedQuinticBezierToolkit.h,
// SmoothSegmentedFunction.h); it must compile against the installed Sinew
// unchanged. ctest checks its last line.
#include <rbdl/addons/geometry/geometry.h>
#include <rbdl/rbdl.h>

#include <cmath>
#include <iostream>
#include <vector>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;
using namespace RigidBodyDynamics::Addons::Geometry;

int main() {
  // SegmentedQuinticBezierToolkit: one C-shaped elbow from (0, 0) with slope 0 to
  // (1, 1) with slope 2.
  double c = SegmentedQuinticBezierToolkit::scaleCurviness(0.5);
  MatrixNd p0 = SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints(0., 0., 0., 1.,
                                                                                    1., 2., c);
  VectorNd xPts = p0.col(0), yPts = p0.col(1);
  double xMid = SegmentedQuinticBezierToolkit::calcQuinticBezierCurveVal(0.5, xPts);
  double dxdu = SegmentedQuinticBezierToolkit::calcQuinticBezierCurveDerivU(0.5, xPts, 1);
  double dydx = SegmentedQuinticBezierToolkit::calcQuinticBezierCurveDerivDYDX(0.5, xPts, yPts, 1);
  double u = SegmentedQuinticBezierToolkit::calcU(xMid, xPts, 1e-12, 20);
  MatrixNd mX(6, 1), mY(6, 1);
  mX.col(0) = xPts;
  mY.col(0) = yPts;
  int idx = SegmentedQuinticBezierToolkit::calcIndex(0.3, mX);
  std::vector<VectorNd> xVec(1, xPts);
  int idxVec = SegmentedQuinticBezierToolkit::calcIndex(0.3, xVec);

  // SmoothSegmentedFunction on the same elbow, linear beyond it.
  SmoothSegmentedFunction curve(mX, mY, 0., 1., 0., 1., 0., 2., "elbow");
  SmoothSegmentedFunction copy;
  copy.updSmoothSegmentedFunction(mX, mY, 0., 1., 0., 1., 0., 2., "copy");
  copy.shift(0.5, 1.0);
  copy.scale(2.0, 1.0);
  copy.setName("shiftedScaled");
  double y = curve.calcValue(0.5);
  double dy = curve.calcDerivative(0.5, 1);
  double d2y = curve.calcDerivative(0.5, 2);
  double xBack = curve.calcInverseValue(y, 0.4);
  double beyond = curve.calcValue(2.0);  // 1 + 2 (2 - 1)
  VectorNd domain = curve.getCurveDomain();
  MatrixNd sampled = curve.calcSampledCurve(2, -0.1, 1.1);
  MatrixNd ctrlX, ctrlY;
  curve.getXControlPoints(ctrlX);  // one row of 6 points per section
  curve.getYControlPoints(ctrlY);
  curve.printCurveToCSVFile(".", "rbdl_compat_geometry_elbow", -0.1, 1.1);

  // Through the Function_ interface, and RBDL's predefined functions.
  const Function& f = curve;
  VectorNd arg(1);
  arg[0] = 0.5;
  std::vector<int> first(1, 0);
  double fy = f.calcValue(arg), fdy = f.calcDerivative(first, arg);
  Function::Constant constant(3.0);
  VectorNd coefficients(3);
  coefficients << 2., -1., 0.5;
  Function::Linear linear(coefficients);         // 2 x0 - x1 + 0.5
  Function::Polynomial quadratic(coefficients);  // 2 x^2 - x + 0.5
  Function::Sinusoid sine(2.0, 3.0, 0.25);
  Function::Step step(1.0, 3.0, 0.0, 2.0);
  VectorNd two(2);
  two << 1., 4.;
  double kValue = constant.calcValue(arg) + linear.calcValue(two) + quadratic.calcValue(arg);
  double kSlope = quadratic.calcDerivative(first, arg) + sine.calcDerivative(first, arg) +
                  step.calcDerivative(first, arg);
  double stepMid = step.calcValue(VectorNd::Constant(1, 1.0));

  std::cout << "elbow y(0.5) " << y << ", dy/dx " << dy << ", x(u=0.5) " << xMid << std::endl;
  bool ok = std::fabs(u - 0.5) < 1e-9 && std::fabs(dydx - curve.calcDerivative(xMid, 1)) < 1e-9 &&
            std::isfinite(dxdu + d2y) && idx == 0 && idxVec == 0 && std::fabs(xBack - 0.5) < 1e-9 &&
            std::fabs(beyond - 3.0) < 1e-12 && domain.size() == 2 && domain[0] == 0. &&
            domain[1] == 1. && sampled.cols() >= 4 && ctrlX.rows() == 1 && ctrlX.cols() == 6 &&
            ctrlY(0, 5) == yPts[5] && ctrlX(0, 5) == xPts[5] && copy.getName() == "shiftedScaled" &&
            std::fabs(copy.calcValue(2.0 * (0.5 + 0.5)) - (y + 1.0)) < 1e-9 && fy == y &&
            fdy == dy && f.getArgumentSize() == 1 && f.getMaxDerivativeOrder() == 6 &&
            std::fabs(kValue - (3.0 + (2. - 4. + 0.5) + (0.5 - 0.5 + 0.5))) < 1e-12 &&
            std::fabs(kSlope - ((4. * 0.5 - 1.) + 6. * std::cos(1.75) + 1.125)) < 1e-12 &&
            std::fabs(stepMid - 2.0) < 1e-12;
  if (!ok) return 1;
  std::cout << "rbdl-compat-geometry: ok" << std::endl;
  return 0;
}
