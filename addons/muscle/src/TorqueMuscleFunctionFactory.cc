// Sinew: the normalised torque-muscle curves (lift-model.md §5.4): chains
// of C2 quintic Bezier corners through prescribed points and slopes.
#include "rbdl/addons/muscle/TorqueMuscleFunctionFactory.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <rbdl/rbdl_errors.h>

#include "BezierChain.h"

namespace RigidBodyDynamics {
namespace Addons {
namespace Muscle {

using namespace RigidBodyDynamics::Math;
using Geometry::SegmentedQuinticBezierToolkit;
typedef TorqueMuscleFunctionFactory::Curve Curve;
using Internal::buildChain;
using Internal::Knot;

namespace {

const double kSqrtEps = std::sqrt(std::numeric_limits<double>::epsilon());

[[noreturn]] void invalid(const std::string& function, const std::string& curve,
                          const std::string& what) {
  throw Errors::RBDLInvalidParameterError("TorqueMuscleFunctionFactory::" + function + " ('" +
                                          curve + "'): " + what);
}

void requireInUnitInterval(double value, const char* name, const std::string& function,
                           const std::string& curve) {
  if (!(value >= 0. && value <= 1.)) {
    std::ostringstream msg;
    msg << name << " must be in [0, 1], got " << value;
    invalid(function, curve, msg.str());
  }
}

}  // namespace

void TorqueMuscleFunctionFactory::createGaussianShapedActiveTorqueAngleCurve(
    double angleAtOneNormTorque, double angularStandardDeviation, const std::string& curveName,
    Curve& out) {
  createGaussianShapedActiveTorqueAngleCurve(angleAtOneNormTorque, angularStandardDeviation, 0., 0.,
                                             0.5, curveName, out);
}

void TorqueMuscleFunctionFactory::createGaussianShapedActiveTorqueAngleCurve(
    double angleAtOneNormTorque, double angularStandardDeviation, double minSlopeAtShoulders,
    double minValueAtShoulders, double curviness, const std::string& curveName, Curve& out) {
  const std::string fn = "createGaussianShapedActiveTorqueAngleCurve";
  if (!(angularStandardDeviation >= kSqrtEps) || !std::isfinite(angleAtOneNormTorque))
    invalid(fn, curveName,
            "the angle must be finite and the standard deviation positive, got " +
                std::to_string(angularStandardDeviation));
  if (!(minSlopeAtShoulders >= 0.)) invalid(fn, curveName, "minSlopeAtShoulders must be >= 0");
  if (!(minValueAtShoulders >= 0. && minValueAtShoulders < std::exp(-0.5)))
    invalid(fn, curveName, "minValueAtShoulders must be in [0, e^-1/2)");
  requireInUnitInterval(curviness, "curviness", fn, curveName);
  const double theta = angleAtOneNormTorque, sigma = angularStandardDeviation;
  // Truncated where the Gaussian falls to max(1e-3, minValue): theta* +- sqrt(-2 ln t) sigma.
  const double cutoff = std::max(1e-3, minValueAtShoulders);
  const double halfWidth = std::sqrt(-2. * std::log(cutoff)) * sigma;
  const double shoulder = std::exp(-0.5);
  const double c = SegmentedQuinticBezierToolkit::scaleCurviness(curviness);
  buildChain({{theta - halfWidth, minValueAtShoulders, minSlopeAtShoulders},
              {theta - sigma, shoulder, shoulder / sigma},
              {theta, 1., 0.},
              {theta + sigma, shoulder, -shoulder / sigma},
              {theta + halfWidth, minValueAtShoulders, -minSlopeAtShoulders}},
             {c, c, c, c}, curveName, out);
}

void TorqueMuscleFunctionFactory::createPassiveTorqueAngleCurve(double angleAtZeroTorque,
                                                                double angleAtOneNormTorque,
                                                                const std::string& curveName,
                                                                Curve& out) {
  const double k1 = 4.6 / (angleAtOneNormTorque - angleAtZeroTorque);
  createPassiveTorqueAngleCurve(angleAtZeroTorque, angleAtOneNormTorque, 0.01 * k1, k1, 0.5,
                                curveName, out);
}

void TorqueMuscleFunctionFactory::createPassiveTorqueAngleCurve(
    double angleAtZeroTorque, double angleAtOneNormTorque, double stiffnessAtLowTorque,
    double stiffnessAtOneNormTorque, double curviness, const std::string& curveName, Curve& out) {
  const std::string fn = "createPassiveTorqueAngleCurve";
  const double range = angleAtOneNormTorque - angleAtZeroTorque;
  const double kLow = stiffnessAtLowTorque, k1 = stiffnessAtOneNormTorque;
  if (!(std::fabs(range) > kSqrtEps))
    invalid(fn, curveName, "the angles at zero and at one normalised torque must differ");
  if (std::fabs(kLow) > 0.9 / std::fabs(range))
    invalid(fn, curveName, "stiffnessAtLowTorque must not exceed 0.9 / |angle range|");
  if (std::fabs(k1) < 1.1 / std::fabs(range))
    invalid(fn, curveName, "stiffnessAtOneNormTorque must be at least 1.1 / |angle range|");
  if (k1 * kLow < 0. || k1 * range < 0.)
    invalid(fn, curveName, "the stiffnesses must have the sign of (angleAtOne - angleAtZero)");
  requireInUnitInterval(curviness, "curviness", fn, curveName);
  const double c = SegmentedQuinticBezierToolkit::scaleCurviness(curviness);
  const Knot zero{angleAtZeroTorque, 0., 0.}, one{angleAtOneNormTorque, 1., k1};
  // The low-torque knot just after the slack angle, on the side of the curve.
  double delta = std::min(0.1 * (1. - std::fabs(1. / k1)), 0.05 * std::fabs(range));
  if (k1 < 0.) delta = -delta;
  const double xLow = angleAtZeroTorque + delta;
  const Knot low{xLow, kLow * (xLow - (angleAtZeroTorque + 0.5 * delta)), kLow};
  if (range > 0.)
    buildChain({zero, low, one}, {c, c}, curveName, out);
  else
    buildChain({one, low, zero}, {c, c}, curveName, out);
}

void TorqueMuscleFunctionFactory::createTorqueVelocityCurve(double tvAtEccentricOmegaMax,
                                                            double tvAtHalfConcentricOmegaMax,
                                                            const std::string& curveName,
                                                            Curve& out) {
  createTorqueVelocityCurve(tvAtEccentricOmegaMax, tvAtHalfConcentricOmegaMax, 0.0, -0.025, 0.0,
                            0.75, curveName, out);
}

void TorqueMuscleFunctionFactory::createTorqueVelocityCurve(
    double tvAtEccentricOmegaMax, double tvAtHalfConcentricOmegaMax,
    double slopeAtConcentricOmegaMax, double slopeNearEccentricOmegaMax,
    double slopeAtEccentricOmegaMax, double eccentricCurviness, const std::string& curveName,
    Curve& out) {
  const std::string fn = "createTorqueVelocityCurve";
  const double fE = tvAtEccentricOmegaMax, fH = tvAtHalfConcentricOmegaMax;
  const double sC = slopeAtConcentricOmegaMax, sE = slopeAtEccentricOmegaMax;
  if (!(fE >= 1.05))
    invalid(fn, curveName, "tvAtEccentricOmegaMax must be >= 1.05, got " + std::to_string(fE));
  if (!(fH >= 0.05 && fH <= 0.45))
    invalid(fn, curveName,
            "tvAtHalfConcentricOmegaMax must be in [0.05, 0.45], got " + std::to_string(fH));
  if (sC > 0. || slopeNearEccentricOmegaMax > 0. || sE > 0.)
    invalid(fn, curveName, "the slopes must be <= 0");
  requireInUnitInterval(eccentricCurviness, "eccentricCurviness", fn, curveName);
  // Concentric side: Hill's hyperbola h(w) = (b - a w) / (b + w) through
  // (0, 1), (0.5, fH) and (1, 0), so a = b.
  const double a = 0.5 * fH / (0.5 - fH), b = a;
  auto hill = [&](double w) { return (b - a * w) / (b + w); };
  auto hillSlope = [&](double w) { return -b * (a + 1.) / ((b + w) * (b + w)); };
  const double mIso = hillSlope(0.), yNearC = hill(0.9), mNearC = hillSlope(0.9);
  // The concentric curviness that makes one corner fit the hyperbola best
  // (10 bisection steps around 0.5, as RBDL).
  auto fitError = [&](double curv) {
    Curve corner;
    buildChain({{0., 1., mIso}, {0.9, yNearC, mNearC}}, {curv}, curveName, corner);
    double error = 0.;
    for (int j = 0; j < 10; ++j) {
      const double w = (j - 1) / 9.;
      error += std::fabs(corner.calcValue(w) - hill(w));
    }
    return error;
  };
  double cBest = 0.5, eBest = fitError(cBest), step = 0.25;
  for (int it = 0; it < 10; ++it) {
    const double cLeft = cBest - step, cRight = cBest + step;
    const double eLeft = fitError(cLeft), eRight = fitError(cRight);
    if (eLeft < eBest) cBest = cLeft, eBest = eLeft;
    if (eRight < eBest) cBest = cRight, eBest = eRight;
    step *= 0.5;
  }
  const double cE = SegmentedQuinticBezierToolkit::scaleCurviness(eccentricCurviness);
  const double yNearE = fE + sE * 0.1;
  buildChain(
      {{-1., fE, sE}, {-0.9, yNearE, sE}, {0., 1., mIso}, {0.9, yNearC, mNearC}, {1., 0., sC}},
      {cE, cE, cBest, cBest}, curveName, out);
}

void TorqueMuscleFunctionFactory::createAnderson2007ActiveTorqueAngleCurve(
    double c2, double c3, const std::string& curveName, Curve& out) {
  if (!(c2 > 0.) || !std::isfinite(c3))
    invalid("createAnderson2007ActiveTorqueAngleCurve", curveName,
            "c2 must be positive and c3 finite, got c2 = " + std::to_string(c2));
  const double h = 0.5 * M_PI / c2;
  auto value = [&](double x) { return std::cos(c2 * (x - c3)); };
  auto slope = [&](double x) { return -c2 * std::sin(c2 * (x - c3)); };
  const double xl = c3 - 0.95 * h, xr = c3 + 0.95 * h;
  const double c = SegmentedQuinticBezierToolkit::scaleCurviness(0.5);
  buildChain({{c3 - 1.05 * h, 0., 0.},
              {xl, value(xl), slope(xl)},
              {c3, 1., 0.},
              {xr, value(xr), slope(xr)},
              {c3 + 1.05 * h, 0., 0.}},
             {c, c, c, c}, curveName, out);
}

void TorqueMuscleFunctionFactory::createAnderson2007ActiveTorqueVelocityCurve(
    double c4, double c5, double c6, double minEccentricMultiplier, double maxEccentricMultiplier,
    const std::string& curveName, Curve& out) {
  const std::string fn = "createAnderson2007ActiveTorqueVelocityCurve";
  if (!(c4 < c5) || !(c4 > 0.) || !(c6 > 0.))
    invalid(fn, curveName, "the coefficients must satisfy 0 < c4 < c5 and c6 > 0");
  if (!(minEccentricMultiplier > 1.) || !(maxEccentricMultiplier > minEccentricMultiplier))
    invalid(fn, curveName, "the eccentric multipliers must satisfy 1 < min < max");
  const double omegaMax = std::fabs(2. * c4 * c5 / (c5 - 3. * c4));
  const double w = 0.5 * omegaMax;
  const double fHalf = std::min(
      0.45, (2. * c4 * c5 + w * (c5 - 3. * c4)) / (2. * c4 * c5 + w * (2. * c5 - 4. * c4)));
  createTorqueVelocityCurve(1.1 + 0.2 * c6, fHalf, curveName, out);
}

void TorqueMuscleFunctionFactory::createAnderson2007PassiveTorqueAngleCurve(
    double scale, double c1, double b1, double k1, double b2, double k2,
    const std::string& curveName, Curve& out) {
  const std::string fn = "createAnderson2007PassiveTorqueAngleCurve";
  if (!(scale > 0.) || !(c1 > 0.)) invalid(fn, curveName, "scale and c1 must be positive");
  const double S = c1 * scale;
  // One-sided: keep the exponential that produces positive torque.
  if (std::fabs(b1) > 0.) {
    if (b1 > 0.)
      b2 = k2 = 0.;
    else
      b1 = k1 = 0.;
  } else if (std::fabs(b2) > 0.) {
    if (b2 > 0.)
      b1 = k1 = 0.;
    else
      b2 = k2 = 0.;
  }
  double b = 0., k = 0.;
  if (std::fabs(b1) > 0. && std::fabs(k1) > 0.)
    b = b1, k = k1;
  else if (std::fabs(b2) > 0. && std::fabs(k2) > 0.)
    b = b2, k = k2;
  const double c = SegmentedQuinticBezierToolkit::scaleCurviness(0.75);
  if (b == 0.) {
    // Flat curve (e.g. knee extension): identically zero (domain [0, 0], as RBDL).
    const MatrixNd P = SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints(
        0., 0., 0., 1., 0., 0., c);
    out.updSmoothSegmentedFunction(P.col(0), P.col(1), 0., 0., 0., 0., 0., 0., curveName);
    return;
  }
  auto g = [&](double x) { return b * std::exp(k * x); };
  auto dg = [&](double x) { return b * k * std::exp(k * x); };
  const double x3 = std::log(std::fabs(S / b)) / k;         // 100 % of S
  const double x1 = std::log(std::fabs(0.01 * S / b)) / k;  // 1 %
  const double x2 = 0.5 * (x1 + x3);
  const double x0 = x1 - 2. * g(x1) / dg(x1);
  std::vector<Knot> knots = {
      {x0, 0., 0.}, {x1, g(x1), dg(x1)}, {x2, g(x2), dg(x2)}, {x3, g(x3), dg(x3)}};
  if (dg(x3) < 0.) knots = {knots[3], knots[2], knots[1], knots[0]};  // rising to the left
  for (Knot& knot : knots) {
    knot.y /= S;
    knot.dydx /= S;
  }
  buildChain(knots, {c, c, c}, curveName, out);
}

void TorqueMuscleFunctionFactory::createTendonTorqueAngleCurve(double angularStretchAtOneNormTorque,
                                                               const std::string& curveName,
                                                               Curve& out) {
  createTendonTorqueAngleCurve(angularStretchAtOneNormTorque, 1.5 / angularStretchAtOneNormTorque,
                               1.0 / 3.0, 0.5, curveName, out);
}

void TorqueMuscleFunctionFactory::createTendonTorqueAngleCurve(
    double angularStretchAtOneNormTorque, double stiffnessAtOneNormTorque,
    double normTorqueAtToeEnd, double curviness, const std::string& curveName, Curve& out) {
  const std::string fn = "createTendonTorqueAngleCurve";
  const double stretch = angularStretchAtOneNormTorque, k = stiffnessAtOneNormTorque;
  const double yToe = normTorqueAtToeEnd;
  if (!(stretch >= kSqrtEps)) invalid(fn, curveName, "the stretch must be positive");
  if (!(k >= 1.1 / stretch)) invalid(fn, curveName, "the stiffness must be at least 1.1 / stretch");
  if (!(yToe >= kSqrtEps && yToe <= 0.99))
    invalid(fn, curveName, "normTorqueAtToeEnd must be in [sqrt(eps), 0.99]");
  requireInUnitInterval(curviness, "curviness", fn, curveName);
  const double c = SegmentedQuinticBezierToolkit::scaleCurviness(curviness);
  const double xToe = (yToe - 1.) / k + stretch;
  const double xFoot = xToe / 10.;
  const double yMid = 0.5 * yToe;
  const double xMid = (yMid - 1.) / k + stretch;
  const double mMid = yMid / (xMid - xFoot);
  const double xCtl = xFoot + 0.5 * (xMid - xFoot);
  buildChain({{0., 0., 0.}, {xCtl, mMid * (xCtl - xFoot), mMid}, {xToe, yToe, k}}, {c, c},
             curveName, out);
}

void TorqueMuscleFunctionFactory::createDampingBlendingCurve(
    double normAngularVelocityAtMaximumDamping, const std::string& curveName, Curve& out) {
  const double v = normAngularVelocityAtMaximumDamping;
  if (!(std::fabs(v) >= kSqrtEps))
    invalid("createDampingBlendingCurve", curveName,
            "the velocity at maximum damping must not be 0");
  const Knot start = v > 0. ? Knot{0., 0., 0.} : Knot{v, 1., 0.};
  const Knot end = v > 0. ? Knot{v, 1., 0.} : Knot{0., 0., 0.};
  const Knot mid{0.5 * (start.x + end.x), 0.5 * (start.y + end.y),
                 2. * (end.y - start.y) / (end.x - start.x)};
  buildChain({start, mid, end}, {0.5, 0.5}, curveName, out);
}

}  // namespace Muscle
}  // namespace Addons
}  // namespace RigidBodyDynamics
