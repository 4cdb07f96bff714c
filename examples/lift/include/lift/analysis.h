// Analyses of the lift model: the static inverse dynamics of a pose with
// constraints (lift-model.md §2.6) and the inverse dynamics of the recorded
// lift with the measured foot and hand loads (stoop2 README §4, §7).
#ifndef SINEW_LIFT_ANALYSIS_H
#define SINEW_LIFT_ANALYSIS_H

#include "lift/lift_model.h"
#include "lift/muscles.h"
#include "lift/stoop2.h"

#include <string>
#include <vector>

namespace sinew {
namespace lift {

/// Joint torques and constraint forces that hold a pose at rest.
struct StaticEquilibrium {
  VectorNd q;
  VectorNd tau;     ///< generalised forces (only actuated joints non-zero), N m
  VectorNd lambda;  ///< constraint multipliers of the phase's set
  PhaseForces forces;
  VectorNd activations;  ///< the 18 activations that produce tau (LiftMuscles::activationsFor)
};

/// Static inverse dynamics (qdot = qddot = 0) of pose q under the phase's
/// constraints, with the nine human joints (and the two exo motors) actuated:
/// InverseDynamicsConstraints with the actuation map. Throws when the pose is
/// not consistent with the constraints (the system would need forces on
/// unactuated coordinates).
StaticEquilibrium staticEquilibrium(const LiftModel& model, const LiftMuscles& muscles, Phase phase,
                                    const VectorNd& q);

/// Mean, standard deviation (n - 1) and peak of |x| over a series, with the
/// time of the peak.
struct AbsoluteStatistics {
  double mean = 0., sd = 0., peak = 0., peak_time = 0.;
};
AbsoluteStatistics absoluteStatistics(const std::vector<double>& x, const std::vector<double>& t);

/// The inverse dynamics of the recorded lift with the human-only model.
struct RecordedLiftAnalysis {
  std::vector<double> time;            ///< s
  std::vector<VectorNd> q, qdot, tau;  ///< 15 coordinates; tau: our inverse dynamics
  std::vector<VectorNd> activations;   ///< 18 per sample
  std::vector<double> residual_fx, residual_fz, residual_my;  ///< pelvis residuals (N, N, N m)
  /// Statistics over rows 1 ... 195 of |Fx|, |Fz|, |My| (our model) and of the
  /// authors' residuals (tau_stoop2.csv columns 3-5, two-legged model).
  AbsoluteStatistics fx, fz, my, authors_fx, authors_fz, authors_my;
  double peak_lumbar_flexion_deg = 0., peak_lumbar_flexion_time = 0.;
  double peak_l5s1_extension_moment = 0., peak_l5s1_time = 0.;  ///< N m, most negative tau_L1
  double peak_knee_flexion_deg = 0., peak_knee_flexion_time = 0.;
  double peak_knee_torque = 0., peak_knee_torque_time = 0.;  ///< signed, largest |tau_knee|
  double peak_hip_flexion_deg = 0., peak_hip_torque = 0.;
  double peak_hip_extensor_activation = 0., peak_hip_extensor_activation_time = 0.;
  /// The same without the joint damping term of eq. 6 (the MTGs alone produce tau).
  double peak_hip_extensor_activation_without_damping = 0.;
  /// Per MTG: peak activation over the trial.
  std::vector<double> peak_activation;
};

/// Inverse dynamics of every sample: q, qdot, qddot of the lumped columns,
/// the whole feet-plate force at its centre of pressure on the foot, the hand
/// load at the wrist-joint centre (box-plate term while the box rests, the
/// box's own dynamics after lift-off), then the activations of each MTG.
RecordedLiftAnalysis analyseRecordedLift(const LiftModel& human_only, const LiftMuscles& muscles,
                                         const Stoop2Trial& trial);

}  // namespace lift
}  // namespace sinew

#endif
