/// @file
/// Fitting a torque muscle to a subject's joint torques (RBDL 3.3
/// TorqueMuscleFittingToolkit, solved here with NLopt's SLSQP instead of
/// Ipopt; NLopt stays a private dependency). Built when the library has
/// RBDL_BUILD_ADDON_MUSCLE_FITTING.
#ifndef RBDL_TORQUEMUSCLEFITTINGTOOLKIT_H
#define RBDL_TORQUEMUSCLEFITTINGTOOLKIT_H

#include <rbdl/rbdl_math.h>

#include "rbdl/addons/muscle/Millard2016TorqueMuscle.h"

namespace RigidBodyDynamics {
namespace Addons {
namespace Muscle {

/// Fits the parameters of a Millard2016TorqueMuscle to joint-torque data.
class RBDL_ADDON_DLLAPI TorqueMuscleFittingToolkit {
 public:
  /// The smallest changes (squared distance of the active-angle scale s_A,
  /// the omega_max scale s_V, the passive blending lambda_P, the passive
  /// offset Delta_P and the strength scale s_tau from their current values)
  /// with which tqMcl produces every torque sample (rad, rad/s, N m) with an
  /// activation at most activationUpperBound, without passive torque above
  /// the samples and with t_P <= passiveTorqueAngleMultiplierUpperBound. The
  /// muscle is never made weaker or slower (s_A, s_V, s_tau >= 1). Samples
  /// with a torque of the other sign are treated as 0. The result is returned
  /// in parametersOfBestFit (fittingConverged tells whether the constraints
  /// hold); apply it with Millard2016TorqueMuscle::setFittedParameters.
  static void fitTorqueMuscleParameters(
      const Millard2016TorqueMuscle& tqMcl, const RigidBodyDynamics::Math::VectorNd& jointAngle,
      const RigidBodyDynamics::Math::VectorNd& jointAngularVelocity,
      const RigidBodyDynamics::Math::VectorNd& jointTorque, double activationUpperBound,
      double passiveTorqueAngleMultiplierUpperBound,
      TorqueMuscleParameterFittingData& parametersOfBestFit, bool verbose = false);
};

}  // namespace Muscle
}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
