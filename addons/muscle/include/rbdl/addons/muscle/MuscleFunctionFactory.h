/// @file
/// RBDL's MuscleFunctionFactory: the normalised curves of line-type
/// (Hill-type) muscles, each a C2 chain of quintic Bezier corners with
/// linear extrapolation beyond its ends. Lengths are normalised by the
/// optimal fibre (or slack tendon) length, velocities by the maximum
/// contraction velocity, forces by the maximum isometric force; angles are
/// in radians. Invalid parameters raise RBDLInvalidParameterError naming the
/// function, the curve and the parameter.
#ifndef RBDL_MUSCLE_FUNCTION_FACTORY_H
#define RBDL_MUSCLE_FUNCTION_FACTORY_H

#include <string>

#include <rbdl/addons/geometry/SegmentedQuinticBezierToolkit.h>
#include <rbdl/addons/geometry/SmoothSegmentedFunction.h>

namespace RigidBodyDynamics {
namespace Addons {
namespace Muscle {

/// Factory of line-type muscle curves (RBDL 3.3's names and arguments).
class MuscleFunctionFactory {
 public:
  /// Active force-length curve of the fibre over the normalised fibre
  /// length: minActiveForceLengthValue (slope 0) at and below lce0, rising
  /// to 1 - plateauSlope (lce2 - lce1) with slope plateauSlope at lce1, 1
  /// (slope 0) at lce2 and back to minActiveForceLengthValue (slope 0) at
  /// and beyond lce3. Needs 0 < lce0 < lce1 < lce2 < lce3,
  /// minActiveForceLengthValue >= 0, 0 <= plateauSlope < 1 / (lce3 - lce2)
  /// and curviness in [0, 1].
  static void createFiberActiveForceLengthCurve(
      double lce0, double lce1, double lce2, double lce3, double minActiveForceLengthValue,
      double plateauSlope, double curviness, const std::string& curveName,
      RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
          smoothSegmentedFunctionToUpdate);

  /// Force-velocity curve over the normalised fibre velocity (negative:
  /// shortening): 0 with slope dydxC at -1, 1 with slope dydxIso at 0 and
  /// fmaxE with slope dydxE at 1; dydxNearC and dydxNearE are the slopes at
  /// -0.9 and 0.9. Needs 0 <= dydxC < dydxNearC < 1 < dydxIso, fmaxE > 1,
  /// 0 <= dydxE < dydxNearE < fmaxE - 1 and both curvinesses in [0, 1].
  static void createFiberForceVelocityCurve(
      double fmaxE, double dydxC, double dydxNearC, double dydxIso, double dydxE, double dydxNearE,
      double concCurviness, double eccCurviness, const std::string& curveName,
      RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
          smoothSegmentedFunctionToUpdate);

  /// The inverse of createFiberForceVelocityCurve with the same arguments:
  /// the normalised fibre velocity at a force-velocity multiplier. Needs in
  /// addition dydxC > 0 and dydxE > 0 (an invertible curve).
  static void createFiberForceVelocityInverseCurve(
      double fmaxE, double dydxC, double dydxNearC, double dydxIso, double dydxE, double dydxNearE,
      double concCurviness, double eccCurviness, const std::string& muscleName,
      RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
          smoothSegmentedFunctionToUpdate);

  /// Compressive force over the pennation angle (rad): 0 (slope 0) up to
  /// phi0, 1 with slope kiso at pi/2. Needs 0 < phi0 < pi/2,
  /// kiso > 1 / (pi/2 - phi0) and curviness in [0, 1].
  static void createFiberCompressiveForcePennationCurve(
      double phi0, double kiso, double curviness, const std::string& curveName,
      RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
          smoothSegmentedFunctionToUpdate);

  /// Compressive force over cos(pennation angle): 1 with slope kiso at 0,
  /// 0 (slope 0) from cosPhi0 on. Needs 0 < cosPhi0 < 1, kiso < -1 / cosPhi0
  /// (negative) and curviness in [0, 1].
  static void createFiberCompressiveForceCosPennationCurve(
      double cosPhi0, double kiso, double curviness, const std::string& curveName,
      RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
          smoothSegmentedFunctionToUpdate);

  /// Compressive force over the normalised fibre length: 1 with slope kiso
  /// at length 0, 0 (slope 0) from l0 on. Needs l0 > 0, kiso < -1 / l0
  /// (negative) and curviness in [0, 1].
  static void createFiberCompressiveForceLengthCurve(
      double l0, double kiso, double curviness, const std::string& curveName,
      RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
          smoothSegmentedFunctionToUpdate);

  /// Passive (tensile) force-length curve of the fibre over the normalised
  /// fibre length: 0 (slope 0) up to 1 + eZero, slope kLow just after it, 1
  /// with slope kIso at 1 + eIso and linear beyond. Needs eIso > eZero,
  /// kIso > 1 / (eIso - eZero), 0 < kLow < kIso and curviness in [0, 1].
  static void createFiberForceLengthCurve(
      double eZero, double eIso, double kLow, double kIso, double curviness,
      const std::string& curveName,
      RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
          smoothSegmentedFunctionToUpdate);

  /// Tendon force over the normalised tendon length: 0 (slope 0) up to 1,
  /// a curved toe up to the force fToe, then the line of slope kIso through
  /// (1 + eIso, 1). Needs 0 < fToe < 1, eIso > 0, kIso > 1 / eIso and
  /// curviness in [0, 1].
  static void createTendonForceLengthCurve(
      double eIso, double kIso, double fToe, double curviness, const std::string& curveName,
      RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
          smoothSegmentedFunctionToUpdate);
};

}  // namespace Muscle
}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
