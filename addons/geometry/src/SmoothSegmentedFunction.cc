// Sinew: C2 curves made of quintic Bezier sections.
#include "rbdl/addons/geometry/SmoothSegmentedFunction.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <rbdl/rbdl_errors.h>

#include "rbdl/addons/geometry/SegmentedQuinticBezierToolkit.h"

namespace RigidBodyDynamics {
namespace Addons {
namespace Geometry {

using namespace RigidBodyDynamics::Math;
typedef SegmentedQuinticBezierToolkit Bezier;

namespace {
// Tolerance and iteration limit of the u(x) solve (RBDL's values).
const double kUTolerance = 1e6 * std::numeric_limits<double>::epsilon();
const int kUMaxIterations = 20;
}  // namespace

SmoothSegmentedFunction::SmoothSegmentedFunction()
    : _numBezierSections(0),
      _x0(NAN),
      _x1(NAN),
      _y0(NAN),
      _y1(NAN),
      _dydx0(NAN),
      _dydx1(NAN),
      _name("NOT_YET_SET") {}

SmoothSegmentedFunction::SmoothSegmentedFunction(const MatrixNd& mX, const MatrixNd& mY, double x0,
                                                 double x1, double y0, double y1, double dydx0,
                                                 double dydx1, const std::string& name)
    : SmoothSegmentedFunction() {
  updSmoothSegmentedFunction(mX, mY, x0, x1, y0, y1, dydx0, dydx1, name);
}

void SmoothSegmentedFunction::updSmoothSegmentedFunction(const MatrixNd& mX, const MatrixNd& mY,
                                                         double x0, double x1, double y0, double y1,
                                                         double dydx0, double dydx1,
                                                         const std::string& name) {
  if (mX.rows() != 6 || mY.rows() != 6 || mX.cols() != mY.cols() || mX.cols() == 0) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << name
        << "': control points must be 6 x n with equal n, got " << mX.rows() << " x " << mX.cols()
        << " and " << mY.rows() << " x " << mY.cols();
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  if (!mX.allFinite() || !mY.allFinite() || !std::isfinite(x0) || !std::isfinite(x1) ||
      !std::isfinite(y0) || !std::isfinite(y1) || !std::isfinite(dydx0) || !std::isfinite(dydx1))
    throw Errors::RBDLInvalidParameterError("SmoothSegmentedFunction '" + name +
                                            "': non-finite control points or end values");
  // RBDL's flat passive curves (e.g. knee extension) are constant with the
  // empty domain [x0, x0]; their x control points do not matter.
  const bool constant =
      x0 == x1 && y0 == y1 && dydx0 == 0. && dydx1 == 0. && (mY.array() == y0).all();
  if (!(x0 < x1) && !constant) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << name << "': expected x0 < x1, got x0 = " << x0
        << ", x1 = " << x1;
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  // The curve is the chain of the sections, from (x0, y0) to (x1, y1): each
  // section starts where the previous one ends. Rounding in the construction
  // of the control points is allowed for, relative to the curve's extent.
  const Eigen::Index last = mX.cols() - 1;
  const double tolerance_x = 1e-9 * (1. + mX.cwiseAbs().maxCoeff());
  const double tolerance_y = 1e-9 * (1. + mY.cwiseAbs().maxCoeff());
  auto expectEqual = [&name](const char* what, double expected, double got, double tolerance) {
    if (std::fabs(expected - got) <= tolerance) return;
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << name << "': inconsistent control points: expected "
        << what << " = " << expected << ", got " << got;
    throw Errors::RBDLInvalidParameterError(msg.str());
  };
  if (!constant) {
    expectEqual("the first x control point (x0)", x0, mX(0, 0), tolerance_x);
    expectEqual("the last x control point (x1)", x1, mX(5, last), tolerance_x);
  }
  expectEqual("the first y control point (y0)", y0, mY(0, 0), tolerance_y);
  expectEqual("the last y control point (y1)", y1, mY(5, last), tolerance_y);
  for (Eigen::Index c = 0; c < last; ++c) {
    if (!constant)
      expectEqual("the start x of a section (the end x of the previous one)", mX(5, c),
                  mX(0, c + 1), tolerance_x);
    expectEqual("the start y of a section (the end y of the previous one)", mY(5, c), mY(0, c + 1),
                tolerance_y);
  }
  _mXVec.clear();
  _mYVec.clear();
  for (Eigen::Index c = 0; c < mX.cols(); ++c) {
    _mXVec.push_back(mX.col(c));
    _mYVec.push_back(mY.col(c));
  }
  _numBezierSections = static_cast<int>(mX.cols());
  _x0 = x0;
  _x1 = x1;
  _y0 = y0;
  _y1 = y1;
  _dydx0 = dydx0;
  _dydx1 = dydx1;
  _name = name;
}

void SmoothSegmentedFunction::checkReady(const char* function) const {
  if (_numBezierSections == 0)
    throw Errors::RBDLInvalidParameterError(std::string("SmoothSegmentedFunction::") + function +
                                            ": the curve has not been set");
}

void SmoothSegmentedFunction::shift(double xShift, double yShift) {
  for (VectorNd& x : _mXVec)
    x.array() += xShift;
  for (VectorNd& y : _mYVec)
    y.array() += yShift;
  _x0 += xShift;
  _x1 += xShift;
  _y0 += yShift;
  _y1 += yShift;
}

void SmoothSegmentedFunction::scale(double xScale, double yScale) {
  if (!(std::fabs(xScale) > std::sqrt(std::numeric_limits<double>::epsilon()))) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << _name << "'::scale: xScale must not be 0, got " << xScale;
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  for (VectorNd& x : _mXVec)
    x *= xScale;
  for (VectorNd& y : _mYVec)
    y *= yScale;
  _x0 *= xScale;
  _x1 *= xScale;
  _y0 *= yScale;
  _y1 *= yScale;
  _dydx0 *= yScale / xScale;
  _dydx1 *= yScale / xScale;
}

double SmoothSegmentedFunction::calcValue(double x) const {
  checkReady("calcValue");
  if (!std::isfinite(x)) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << _name << "'::calcValue: x = " << x << " is not finite";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  if (x < _x0) return _y0 + _dydx0 * (x - _x0);
  if (x > _x1) return _y1 + _dydx1 * (x - _x1);
  const int i = Bezier::calcIndex(x, _mXVec);
  const double u = Bezier::calcU(x, _mXVec[i], kUTolerance, kUMaxIterations);
  return Bezier::calcQuinticBezierCurveVal(u, _mYVec[i]);
}

double SmoothSegmentedFunction::calcDerivative(double x, int order) const {
  checkReady("calcDerivative");
  if (order < 0 || order > 6) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << _name << "'::calcDerivative: order must be 0 to 6, got "
        << order;
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  if (order == 0) return calcValue(x);
  if (!std::isfinite(x)) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << _name << "'::calcDerivative: x = " << x
        << " is not finite";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  if (x < _x0) return order == 1 ? _dydx0 : 0.;
  if (x > _x1) return order == 1 ? _dydx1 : 0.;
  const int i = Bezier::calcIndex(x, _mXVec);
  const double u = Bezier::calcU(x, _mXVec[i], kUTolerance, kUMaxIterations);
  return Bezier::calcQuinticBezierCurveDerivDYDX(u, _mXVec[i], _mYVec[i], order);
}

void SmoothSegmentedFunction::calcValueAndDerivative(double x, double& value, double& slope) const {
  checkReady("calcValueAndDerivative");
  if (!std::isfinite(x)) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << _name << "'::calcValueAndDerivative: x = " << x
        << " is not finite";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  if (x < _x0) {
    value = _y0 + _dydx0 * (x - _x0), slope = _dydx0;
    return;
  }
  if (x > _x1) {
    value = _y1 + _dydx1 * (x - _x1), slope = _dydx1;
    return;
  }
  const int i = Bezier::calcIndex(x, _mXVec);
  const double u = Bezier::calcU(x, _mXVec[i], kUTolerance, kUMaxIterations);
  value = Bezier::calcQuinticBezierCurveVal(u, _mYVec[i]);
  slope = Bezier::calcQuinticBezierCurveDerivDYDX(u, _mXVec[i], _mYVec[i], 1);
}

double SmoothSegmentedFunction::calcInverseValue(double y, double xGuess) const {
  checkReady("calcInverseValue");
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < _numBezierSections; ++i) {
    const VectorNd& Y = _mYVec[i];
    if ((y - Y[0]) * (Y[5] - y) >= 0.) {
      const double distance = std::fabs(xGuess - _mXVec[i][0]) + std::fabs(_mXVec[i][5] - xGuess);
      if (distance < best_distance) best_distance = distance, best = i;
    }
  }
  if (best >= 0) {
    const double u = Bezier::calcU(y, _mYVec[best], kUTolerance, kUMaxIterations);
    return Bezier::calcQuinticBezierCurveVal(u, _mXVec[best]);
  }
  const double eps = std::numeric_limits<double>::epsilon();
  if ((y - _y1) * _dydx1 >= 0. && std::fabs(_dydx1) > eps) return (y - _y1) / _dydx1 + _x1;
  if ((_y0 - y) * _dydx0 >= 0. && std::fabs(_dydx0) > eps) return (y - _y0) / _dydx0 + _x0;
  return NAN;
}

std::string SmoothSegmentedFunction::getName() const {
  return _name;
}
void SmoothSegmentedFunction::setName(const std::string& name) {
  _name = name;
}

VectorNd SmoothSegmentedFunction::getCurveDomain() const {
  VectorNd domain = VectorNd::Zero(2);
  if (_numBezierSections == 0) return domain;
  domain[0] = _mXVec.front()[0];
  domain[1] = _mXVec.back()[5];
  return domain;
}

void SmoothSegmentedFunction::getXControlPoints(MatrixNd& mat) const {
  mat.resize(_numBezierSections, 6);
  for (int i = 0; i < _numBezierSections; ++i)
    mat.row(i) = _mXVec[i].transpose();
}

void SmoothSegmentedFunction::getYControlPoints(MatrixNd& mat) const {
  mat.resize(_numBezierSections, 6);
  for (int i = 0; i < _numBezierSections; ++i)
    mat.row(i) = _mYVec[i].transpose();
}

MatrixNd SmoothSegmentedFunction::calcSampledCurve(int maxOrder, double domainMin,
                                                   double domainMax) const {
  checkReady("calcSampledCurve");
  if (maxOrder < 0 || maxOrder > 6) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << _name
        << "'::calcSampledCurve: maxOrder must be 0 to 6, got " << maxOrder;
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  // 10 points before the domain, 100 per section inside, 10 after.
  std::vector<double> xs;
  const double before = std::min(domainMin, _x0 - 0.1 * (_x1 - _x0));
  const double after = std::max(domainMax, _x1 + 0.1 * (_x1 - _x0));
  for (int k = 0; k < 10; ++k)
    xs.push_back(before + (_x0 - before) * k / 10.);
  for (int i = 0; i < _numBezierSections; ++i)
    for (int k = (i == 0 ? 0 : 1); k < 100; ++k)
      xs.push_back(Bezier::calcQuinticBezierCurveVal(k / 99., _mXVec[i]));
  for (int k = 1; k <= 10; ++k)
    xs.push_back(_x1 + (after - _x1) * k / 10.);
  MatrixNd out(xs.size(), maxOrder + 2);
  for (size_t r = 0; r < xs.size(); ++r) {
    out(r, 0) = xs[r];
    for (int order = 0; order <= maxOrder; ++order)
      out(r, order + 1) = calcDerivative(xs[r], order);
  }
  return out;
}

void SmoothSegmentedFunction::printCurveToCSVFile(const std::string& path,
                                                  const std::string& fileNameWithoutExtension,
                                                  double domainMin, double domainMax) const {
  const MatrixNd samples = calcSampledCurve(2, domainMin, domainMax);
  const std::string file =
      (path.empty() ? std::string() : path + "/") + fileNameWithoutExtension + ".csv";
  std::ofstream out(file);
  if (!out)
    throw Errors::RBDLInvalidFileError(
        "SmoothSegmentedFunction::printCurveToCSVFile: cannot open '" + file + "' for writing");
  out.precision(17);
  out << "x,y,dy/dx,d2y/dx2\n";
  for (Eigen::Index r = 0; r < samples.rows(); ++r)
    out << samples(r, 0) << "," << samples(r, 1) << "," << samples(r, 2) << "," << samples(r, 3)
        << "\n";
  if (!out)
    throw Errors::RBDLInvalidFileError("SmoothSegmentedFunction::printCurveToCSVFile: writing '" +
                                       file + "' failed");
}

double SmoothSegmentedFunction::calcValue(const VectorNd& x) const {
  if (x.size() != 1) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << _name << "'::calcValue: expected 1 argument, got "
        << x.size();
    throw Errors::RBDLDofMismatchError(msg.str());
  }
  return calcValue(x[0]);
}

double SmoothSegmentedFunction::calcDerivative(const std::vector<int>& derivComponents,
                                               const VectorNd& x) const {
  if (x.size() != 1 || derivComponents.size() > 6) {
    std::ostringstream msg;
    msg << "SmoothSegmentedFunction '" << _name << "'::calcDerivative: expected 1 argument and at "
        << "most 6 derivative components, got " << x.size() << " and " << derivComponents.size();
    throw Errors::RBDLDofMismatchError(msg.str());
  }
  for (int component : derivComponents)
    if (component != 0)
      throw Errors::RBDLDofMismatchError("SmoothSegmentedFunction '" + _name +
                                         "'::calcDerivative: the only argument is component 0");
  return calcDerivative(x[0], static_cast<int>(derivComponents.size()));
}

}  // namespace Geometry
}  // namespace Addons
}  // namespace RigidBodyDynamics
