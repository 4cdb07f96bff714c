/// @file
/// The normalised curves of torque muscles (RBDL 3.3
/// TorqueMuscleFunctionFactory). Angles in rad; torque-velocity curves take
/// the normalised fiber angular velocity w = omega / omega_max (+1 fully
/// concentric, -1 fully eccentric). The mathematics follows lift-model.md §5.4.
/// Invalid parameters raise RBDLInvalidParameterError naming the curve.
#ifndef RBDL_TORQUEMUSCLEFUNCTIONFACTORY_H
#define RBDL_TORQUEMUSCLEFUNCTIONFACTORY_H

#include <string>

#include <rbdl/addons/geometry/SegmentedQuinticBezierToolkit.h>
#include <rbdl/addons/geometry/SmoothSegmentedFunction.h>

namespace RigidBodyDynamics {
namespace Addons {
namespace Muscle {

/// Static factories of the normalised torque-muscle curves; each writes its
/// result into smoothSegmentedFunctionToUpdate, named curveName.
class RBDL_ADDON_DLLAPI TorqueMuscleFunctionFactory {
 public:
  typedef RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction Curve;  ///< A curve.

  /// Anderson 2007 active torque-angle curve fitted to cos(c2 (theta - c3)).
  static void createAnderson2007ActiveTorqueAngleCurve(double c2, double c3,
                                                       const std::string& curveName,
                                                       Curve& smoothSegmentedFunctionToUpdate);
  /// Anderson 2007 torque-velocity curve (the eccentric multipliers are only validated).
  static void createAnderson2007ActiveTorqueVelocityCurve(double c4, double c5, double c6,
                                                          double minEccentricMultiplier,
                                                          double maxEccentricMultiplier,
                                                          const std::string& curveName,
                                                          Curve& smoothSegmentedFunctionToUpdate);
  /// Anderson 2007 passive curve b e^(k theta) / (c1 scale), one-sided.
  static void createAnderson2007PassiveTorqueAngleCurve(double scale, double c1, double b1,
                                                        double k1, double b2, double k2,
                                                        const std::string& curveName,
                                                        Curve& smoothSegmentedFunctionToUpdate);
  /// tv(-1) = tvAtEccentricOmegaMax, tv(0) = 1, tv(0.5) = tvAtHalfConcentricOmegaMax, tv(1) = 0.
  static void createTorqueVelocityCurve(double tvAtEccentricOmegaMax,
                                        double tvAtHalfConcentricOmegaMax,
                                        const std::string& curveName,
                                        Curve& smoothSegmentedFunctionToUpdate);
  /// As the short form (which uses slopes 0, -0.025, 0 and curviness 0.75),
  /// with the slopes at w = 1, near w = -1 and at w = -1 and the curviness of
  /// the eccentric side in [0, 1].
  static void createTorqueVelocityCurve(double tvAtEccentricOmegaMax,
                                        double tvAtHalfConcentricOmegaMax,
                                        double slopeAtConcentricOmegaMax,
                                        double slopeNearEccentricOmegaMax,
                                        double slopeAtEccentricOmegaMax, double eccentricCurviness,
                                        const std::string& curveName,
                                        Curve& smoothSegmentedFunctionToUpdate);
  /// 0 at angleAtZeroTorque with zero slope, 1 at angleAtOneNormTorque.
  static void createPassiveTorqueAngleCurve(double angleAtZeroTorque, double angleAtOneNormTorque,
                                            const std::string& curveName,
                                            Curve& smoothSegmentedFunctionToUpdate);
  /// As the short form (which uses k1 = 4.6 / (angleAtOneNormTorque -
  /// angleAtZeroTorque), 0.01 k1 and curviness 0.5), with the stiffnesses
  /// (1/rad) at low torque and at one normalised torque.
  static void createPassiveTorqueAngleCurve(double angleAtZeroTorque, double angleAtOneNormTorque,
                                            double stiffnessAtLowTorque,
                                            double stiffnessAtOneNormTorque, double curviness,
                                            const std::string& curveName,
                                            Curve& smoothSegmentedFunctionToUpdate);
  /// Gaussian exp(-(theta - theta*)^2 / (2 sigma^2)), truncated where it is 1e-3.
  static void createGaussianShapedActiveTorqueAngleCurve(double angleAtOneNormTorque,
                                                         double angularStandardDeviation,
                                                         const std::string& curveName,
                                                         Curve& smoothSegmentedFunctionToUpdate);
  /// As the short form (which uses 0, 0 and curviness 0.5), with the smallest
  /// slope and value at the shoulders of the curve.
  static void createGaussianShapedActiveTorqueAngleCurve(
      double angleAtOneNormTorque, double angularStandardDeviation, double minSlopeAtShoulders,
      double minValueAtShoulders, double curviness, const std::string& curveName,
      Curve& smoothSegmentedFunctionToUpdate);
  /// Tendon torque-angle curve (not used by the rigid-tendon Millard2016TorqueMuscle).
  static void createTendonTorqueAngleCurve(double angularStretchAtOneNormTorque,
                                           const std::string& curveName,
                                           Curve& smoothSegmentedFunctionToUpdate);
  /// As the short form (which uses 1.5 / stretch, 1/3 and curviness 0.5),
  /// with the stiffness at one normalised torque and the torque at the end of the toe.
  static void createTendonTorqueAngleCurve(double angularStretchAtOneNormTorque,
                                           double stiffnessAtOneNormTorque,
                                           double normTorqueAtToeEnd, double curviness,
                                           const std::string& curveName,
                                           Curve& smoothSegmentedFunctionToUpdate);
  /// C2 sigmoid from 0 to 1 (not used by Millard2016TorqueMuscle).
  static void createDampingBlendingCurve(double normAngularVelocityAtMaximumDamping,
                                         const std::string& curveName,
                                         Curve& smoothSegmentedFunctionToUpdate);
};

}  // namespace Muscle
}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
