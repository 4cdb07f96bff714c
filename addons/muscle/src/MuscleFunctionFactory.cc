// Sinew: RBDL's line-type muscle curves, as chains of C2 quintic Bezier
// corners through points and slopes that define each curve.
#include "rbdl/addons/muscle/MuscleFunctionFactory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <rbdl/rbdl_errors.h>

#include "BezierChain.h"

namespace RigidBodyDynamics {
namespace Addons {
namespace Muscle {

using Geometry::SegmentedQuinticBezierToolkit;
using Geometry::SmoothSegmentedFunction;
using Internal::buildChain;
using Internal::Knot;

namespace {

/// Raises the factory's error unless `ok`: "expected <expected>, got <value>".
void require(bool ok, const char* function, const std::string& curve, const char* parameter,
             const char* expected, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << "MuscleFunctionFactory::" << function << " ('" << curve << "'): " << parameter
      << ": expected " << expected << ", got " << value;
  throw Errors::RBDLInvalidParameterError(msg.str());
}

/// Checks a curviness argument and returns it scaled for the corner sections.
double checkedCurviness(double curviness, const char* function, const std::string& curve,
                        const char* parameter = "curviness") {
  require(curviness >= 0. && curviness <= 1., function, curve, parameter, "a value in [0, 1]",
          curviness);
  return SegmentedQuinticBezierToolkit::scaleCurviness(curviness);
}

/// The force-velocity curve, or with `inverse` its mirror about y = x, as a
/// chain through the knots (normalised velocity, multiplier, slope): the ends
/// at -1 and 1, the isometric point and the two near-end points at -0.9 and
/// 0.9, placed by the trapezoid rule so that every corner of the chain has
/// its tangents meeting between its points. The inverse needs non-zero end
/// slopes.
void buildForceVelocity(const char* function, const std::string& curve, double fmaxE, double dydxC,
                        double dydxNearC, double dydxIso, double dydxE, double dydxNearE,
                        double concCurviness, double eccCurviness, bool inverse,
                        SmoothSegmentedFunction& out) {
  require(fmaxE > 1. && std::isfinite(fmaxE), function, curve, "fmaxE", "a value > 1", fmaxE);
  require(inverse ? dydxC > 0. : dydxC >= 0., function, curve, "dydxC",
          inverse ? "a value > 0 (an invertible curve)" : "a value >= 0", dydxC);
  require(dydxNearC > dydxC && dydxNearC < 1., function, curve, "dydxNearC",
          "a value in (dydxC, 1)", dydxNearC);
  require(dydxIso > 1. && std::isfinite(dydxIso), function, curve, "dydxIso", "a value > 1",
          dydxIso);
  require(inverse ? dydxE > 0. : dydxE >= 0., function, curve, "dydxE",
          inverse ? "a value > 0 (an invertible curve)" : "a value >= 0", dydxE);
  require(dydxNearE > dydxE && dydxNearE < fmaxE - 1., function, curve, "dydxNearE",
          "a value in (dydxE, fmaxE - 1)", dydxNearE);
  const double cC = checkedCurviness(concCurviness, function, curve, "concCurviness");
  const double cE = checkedCurviness(eccCurviness, function, curve, "eccCurviness");
  const double step = 0.1;
  buildChain({{-1., 0., dydxC},
              {-1. + step, 0.5 * step * (dydxC + dydxNearC), dydxNearC},
              {0., 1., dydxIso},
              {1. - step, fmaxE - 0.5 * step * (dydxE + dydxNearE), dydxNearE},
              {1., fmaxE, dydxE}},
             {cC, cC, cE, cE}, curve, out, inverse);
}

}  // namespace

void MuscleFunctionFactory::createFiberActiveForceLengthCurve(
    double lce0, double lce1, double lce2, double lce3, double minActiveForceLengthValue,
    double plateauSlope, double curviness, const std::string& curveName,
    SmoothSegmentedFunction& smoothSegmentedFunctionToUpdate) {
  const char* fn = "createFiberActiveForceLengthCurve";
  require(lce0 > 0., fn, curveName, "lce0", "a value > 0", lce0);
  require(lce1 > lce0, fn, curveName, "lce1", "a value > lce0", lce1);
  require(lce2 > lce1, fn, curveName, "lce2", "a value > lce1", lce2);
  require(lce3 > lce2 && std::isfinite(lce3), fn, curveName, "lce3", "a value > lce2", lce3);
  const double ylow = minActiveForceLengthValue;
  require(ylow >= 0. && ylow < 1., fn, curveName, "minActiveForceLengthValue", "a value in [0, 1)",
          ylow);
  require(plateauSlope >= 0., fn, curveName, "plateauSlope", "a value >= 0", plateauSlope);
  // The plateau's tangent at lce1 reaches 1 half-way to lce2.
  const double y1 = 1. - 0.5 * plateauSlope * (lce2 - lce1);
  require(plateauSlope < (y1 - ylow) / (lce1 - lce0), fn, curveName, "plateauSlope",
          "a slope below the mean slope of the ascending limb", plateauSlope);
  const double c = checkedCurviness(curviness, fn, curveName);
  // Both limbs pass through their mid-points 1.25 times as steep as their chords.
  const double rise = 1.25 * (y1 - ylow) / (lce1 - lce0);
  const double fall = 1.25 * (ylow - 1.) / (lce3 - lce2);
  buildChain({{lce0, ylow, 0.},
              {0.5 * (lce0 + lce1), 0.5 * (ylow + y1), rise},
              {lce1, y1, plateauSlope},
              {lce2, 1., 0.},
              {0.5 * (lce2 + lce3), 0.5 * (1. + ylow), fall},
              {lce3, ylow, 0.}},
             std::vector<double>(5, c), curveName, smoothSegmentedFunctionToUpdate);
}

void MuscleFunctionFactory::createFiberForceVelocityCurve(
    double fmaxE, double dydxC, double dydxNearC, double dydxIso, double dydxE, double dydxNearE,
    double concCurviness, double eccCurviness, const std::string& curveName,
    SmoothSegmentedFunction& smoothSegmentedFunctionToUpdate) {
  buildForceVelocity("createFiberForceVelocityCurve", curveName, fmaxE, dydxC, dydxNearC, dydxIso,
                     dydxE, dydxNearE, concCurviness, eccCurviness, false,
                     smoothSegmentedFunctionToUpdate);
}

void MuscleFunctionFactory::createFiberForceVelocityInverseCurve(
    double fmaxE, double dydxC, double dydxNearC, double dydxIso, double dydxE, double dydxNearE,
    double concCurviness, double eccCurviness, const std::string& muscleName,
    SmoothSegmentedFunction& smoothSegmentedFunctionToUpdate) {
  buildForceVelocity("createFiberForceVelocityInverseCurve", muscleName, fmaxE, dydxC, dydxNearC,
                     dydxIso, dydxE, dydxNearE, concCurviness, eccCurviness, true,
                     smoothSegmentedFunctionToUpdate);
}

void MuscleFunctionFactory::createFiberCompressiveForcePennationCurve(
    double phi0, double kiso, double curviness, const std::string& curveName,
    SmoothSegmentedFunction& smoothSegmentedFunctionToUpdate) {
  const char* fn = "createFiberCompressiveForcePennationCurve";
  const double half_pi = 2. * std::atan(1.);
  require(phi0 > 0. && phi0 < half_pi, fn, curveName, "phi0", "an angle in (0, pi/2) rad", phi0);
  require(kiso > 1. / (half_pi - phi0) && std::isfinite(kiso), fn, curveName, "kiso",
          "a stiffness > 1 / (pi/2 - phi0)", kiso);
  const double c = checkedCurviness(curviness, fn, curveName);
  buildChain({{phi0, 0., 0.}, {half_pi, 1., kiso}}, {c}, curveName,
             smoothSegmentedFunctionToUpdate);
}

void MuscleFunctionFactory::createFiberCompressiveForceCosPennationCurve(
    double cosPhi0, double kiso, double curviness, const std::string& curveName,
    SmoothSegmentedFunction& smoothSegmentedFunctionToUpdate) {
  const char* fn = "createFiberCompressiveForceCosPennationCurve";
  require(cosPhi0 > 0. && cosPhi0 < 1., fn, curveName, "cosPhi0", "a value in (0, 1)", cosPhi0);
  require(kiso < -1. / cosPhi0 && std::isfinite(kiso), fn, curveName, "kiso",
          "a (negative) stiffness < -1 / cosPhi0", kiso);
  const double c = checkedCurviness(curviness, fn, curveName);
  buildChain({{0., 1., kiso}, {cosPhi0, 0., 0.}}, {c}, curveName, smoothSegmentedFunctionToUpdate);
}

void MuscleFunctionFactory::createFiberCompressiveForceLengthCurve(
    double l0, double kiso, double curviness, const std::string& curveName,
    SmoothSegmentedFunction& smoothSegmentedFunctionToUpdate) {
  const char* fn = "createFiberCompressiveForceLengthCurve";
  require(l0 > 0. && std::isfinite(l0), fn, curveName, "l0", "a length > 0", l0);
  require(kiso < -1. / l0 && std::isfinite(kiso), fn, curveName, "kiso",
          "a (negative) stiffness < -1 / l0", kiso);
  const double c = checkedCurviness(curviness, fn, curveName);
  buildChain({{0., 1., kiso}, {l0, 0., 0.}}, {c}, curveName, smoothSegmentedFunctionToUpdate);
}

void MuscleFunctionFactory::createFiberForceLengthCurve(
    double eZero, double eIso, double kLow, double kIso, double curviness,
    const std::string& curveName, SmoothSegmentedFunction& smoothSegmentedFunctionToUpdate) {
  const char* fn = "createFiberForceLengthCurve";
  require(std::isfinite(eZero), fn, curveName, "eZero", "a finite strain", eZero);
  require(eIso > eZero && std::isfinite(eIso), fn, curveName, "eIso", "a strain > eZero", eIso);
  require(kIso > 1. / (eIso - eZero) && std::isfinite(kIso), fn, curveName, "kIso",
          "a stiffness > 1 / (eIso - eZero)", kIso);
  require(kLow > 0. && kLow < kIso, fn, curveName, "kLow", "a stiffness in (0, kIso)", kLow);
  const double c = checkedCurviness(curviness, fn, curveName);
  const double xZero = 1. + eZero, xIso = 1. + eIso;
  // The low-force knot just after the slack length, on the line of slope
  // kLow through the point half-way to it.
  const double delta = std::min(0.1 / kIso, 0.1 * (xIso - xZero));
  const double xLow = xZero + delta, yLow = 0.5 * kLow * delta;
  require(yLow + kLow * (xIso - xLow) < 1., fn, curveName, "kLow",
          "a stiffness whose line from the slack length stays below 1 at 1 + eIso", kLow);
  buildChain({{xZero, 0., 0.}, {xLow, yLow, kLow}, {xIso, 1., kIso}}, {c, c}, curveName,
             smoothSegmentedFunctionToUpdate);
}

void MuscleFunctionFactory::createTendonForceLengthCurve(
    double eIso, double kIso, double fToe, double curviness, const std::string& curveName,
    SmoothSegmentedFunction& smoothSegmentedFunctionToUpdate) {
  const char* fn = "createTendonForceLengthCurve";
  require(eIso > 0. && std::isfinite(eIso), fn, curveName, "eIso", "a strain > 0", eIso);
  require(kIso > 1. / eIso && std::isfinite(kIso), fn, curveName, "kIso", "a stiffness > 1 / eIso",
          kIso);
  require(fToe > 0. && fToe < 1., fn, curveName, "fToe", "a force in (0, 1)", fToe);
  const double c = checkedCurviness(curviness, fn, curveName);
  // The toe ends on the linear region's line through (1 + eIso, 1).
  const double xToe = 1. + eIso - (1. - fToe) / kIso;
  buildChain({{1., 0., 0.}, {xToe, fToe, kIso}}, {c}, curveName, smoothSegmentedFunctionToUpdate);
}

}  // namespace Muscle
}  // namespace Addons
}  // namespace RigidBodyDynamics
