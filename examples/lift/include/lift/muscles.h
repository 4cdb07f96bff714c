// The 18 muscle torque generators of the lift model (lift-model.md §5.2,
// §5.5), the joint damping of §5.6 and the net joint torque of eq. 6.
#ifndef SINEW_LIFT_MUSCLES_H
#define SINEW_LIFT_MUSCLES_H

#include "lift/lift_model.h"

#include <rbdl/addons/muscle/muscle.h>

#include <array>
#include <string>
#include <vector>

namespace sinew {
namespace lift {

/// One MTG attached to a model coordinate.
struct JointMtg {
  std::string name;  ///< e.g. "hip extensor"
  int coordinate;    ///< index into q of the joint it drives
  /// The MTG sees c q and c qdot (c = 2 for the lumbar MTGs: each of the two
  /// lumbar joints sees the total lumbar flexion, §5.1).
  double coordinate_factor;
  RigidBodyDynamics::Addons::Muscle::Millard2016TorqueMuscle muscle;
};

/// The net joint torques of eq. 6 with their partial derivatives. Each joint
/// torque depends only on its own coordinate's angle and velocity and on its
/// two MTGs' activations, so the derivatives are diagonal (stored as vectors).
struct JointTorqueDerivatives {
  VectorNd tau;         ///< N m (dof_count), as LiftMuscles::netJointTorques
  VectorNd dtau_dq;     ///< d tau_i / d q_i, N m/rad (dof_count)
  VectorNd dtau_dqdot;  ///< d tau_i / d qdot_i, N m s/rad (dof_count), damping included
  /// d tau_c / d a_k, N m (18), c the coordinate of MTG k.
  VectorNd dtau_dactivation;
};

/// The 18 MTGs in the order (extensor, flexor) of hip, knee, ankle, lumbar 1,
/// lumbar 2, neck, shoulder, elbow, wrist (the wrist's "extensor" slot is the
/// ulnar deviator), with the damping coefficient of each of the nine joints.
class LiftMuscles {
 public:
  static constexpr int kMtgCount = 18;
  static constexpr int kJointCount = 9;

  /// Builds the MTGs for the coordinates of `model` (§5.2 with the
  /// adjustments of §5.5 in the authors' order). `wrist_passive_scale` is s_P
  /// of both wrist MTGs: 0 (no passive wrist torque) reproduces the authors'
  /// human-only solution, 1 their exo solution (docs/lift-study.md, "The
  /// authors' formulation"). Throws RBDLInvalidParameterError for a negative
  /// or non-finite scale.
  explicit LiftMuscles(const LiftModel& model, double wrist_passive_scale = 0.);

  const std::vector<JointMtg>& mtgs() const { return mtgs_; }
  /// Damping coefficient beta (N m s/rad) of joint j in hip ... wrist order (§5.6).
  double damping(int joint) const { return damping_.at(joint); }
  /// Names of the nine joints ("hip", ..., "wrist").
  static const std::array<const char*, kJointCount>& jointNames();

  /// Torque of MTG k (N m, model sign) at the model state.
  double mtgTorque(int k, const VectorNd& q, const VectorNd& qdot, double activation) const;

  /// The generalised forces of eq. 6 (size dof_count): for each of the nine
  /// joints tau = tau_ext + tau_flex - beta qdot; zero for the floating bases,
  /// the box and the exo. `activations` has 18 entries in [0, 1] (values
  /// outside are evaluated as given; the OCP bounds them).
  VectorNd netJointTorques(const VectorNd& q, const VectorNd& qdot,
                           const VectorNd& activations) const;

  /// netJointTorques with its exact partial derivatives (the MTGs' analytic
  /// TorqueMuscleInfo slopes), same arguments and errors.
  JointTorqueDerivatives netJointTorqueDerivatives(const VectorNd& q, const VectorNd& qdot,
                                                   const VectorNd& activations) const;

  /// The activations (18) that produce the given net joint torques (size
  /// dof_count, only the nine joints are read) at (q, qdot): per joint, the
  /// MTG acting in the direction of the torque still needed after both
  /// passive torques and the damping is activated, the antagonist stays at 0.
  /// Activations above 1 mean the joint cannot produce the torque.
  VectorNd activationsFor(const VectorNd& q, const VectorNd& qdot, const VectorNd& tau) const;

 private:
  void checkState(const VectorNd& q, const VectorNd& qdot, const char* function) const;

  std::vector<JointMtg> mtgs_;
  std::array<double, kJointCount> damping_;
  std::array<int, kJointCount> joint_coordinates_;
  unsigned int dof_count_;
};

}  // namespace lift
}  // namespace sinew

#endif
