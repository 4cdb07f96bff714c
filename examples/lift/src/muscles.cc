// The lift model's MTGs (lift-model.md §5).
#include "lift/muscles.h"

#include <rbdl/rbdl_errors.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace sinew {
namespace lift {

using namespace RigidBodyDynamics::Addons::Muscle;
using RigidBodyDynamics::Errors::RBDLInvalidParameterError;
using RigidBodyDynamics::Errors::RBDLSizeMismatchError;

namespace {

/// One row of §5.2 with the adjustments of §5.5 that apply to it.
struct MtgRow {
  const char* name;
  int joint;          // 0..8: hip ... wrist
  int gymnast_entry;  // curves
  double angle_sign, torque_sign;
  double strength_factor;    // on the data set's tau_o (x2 for lumped limbs, x1.2846 hip ext.)
  double tau_override;       // > 0: tau_o instead (neck: 50 N m)
  double omega_factor;       // on the data set's omega_max (x1.5 hip extensor)
  double passive_scale;      // s_P (1; 0 neck and wrist; 0.025 elbow flexor); < 0: fitted
  double coordinate_factor;  // c (2 for the lumbar MTGs)
};

constexpr double kHipExtensorStrength = 1.284634044566721;  // §5.5 step 5
constexpr double kFitted = -1.;
constexpr int kWristJoint = 8;

const MtgRow kRows[LiftMuscles::kMtgCount] = {
    {"hip extensor", 0, Gymnast::HipExtension, -1, 1, 2. * kHipExtensorStrength, 0., 1.5, kFitted,
     1},
    {"hip flexor", 0, Gymnast::HipFlexion, -1, -1, 2., 0., 1., 1., 1},
    {"knee extensor", 1, Gymnast::KneeExtension, 1, -1, 2., 0., 1., 1., 1},
    {"knee flexor", 1, Gymnast::KneeFlexion, 1, 1, 2., 0., 1., 1., 1},
    {"ankle extensor", 2, Gymnast::AnkleExtension, -1, 1, 2., 0., 1., 1., 1},
    {"ankle flexor", 2, Gymnast::AnkleFlexion, -1, -1, 2., 0., 1., 1., 1},
    {"lumbar 1 extensor", 3, Gymnast::LumbarExtension, 1, -1, 1., 0., 1., 1., 2},
    {"lumbar 1 flexor", 3, Gymnast::LumbarFlexion, 1, 1, 1., 0., 1., 1., 2},
    {"lumbar 2 extensor", 4, Gymnast::LumbarExtension, 1, -1, 1., 0., 1., 1., 2},
    {"lumbar 2 flexor", 4, Gymnast::LumbarFlexion, 1, 1, 1., 0., 1., 1., 2},
    {"neck extensor", 5, Gymnast::HipExtension, 1, -1, 1., 50., 1., 0., 1},
    {"neck flexor", 5, Gymnast::HipFlexion, 1, 1, 1., 50., 1., 0., 1},
    {"shoulder extensor", 6, Gymnast::ShoulderExtension, -1, 1, 2., 0., 1., 1., 1},
    {"shoulder flexor", 6, Gymnast::ShoulderFlexion, -1, -1, 2., 0., 1., 1., 1},
    {"elbow extensor", 7, Gymnast::ElbowExtension, -1, 1, 2., 0., 1., 1., 1},
    {"elbow flexor", 7, Gymnast::ElbowFlexion, -1, -1, 2., 0., 1., 0.025, 1},
    // The wrist's passive scale is the constructor's (see muscles.h).
    {"wrist ulnar deviator", 8, Gymnast::WristUlnarDeviation, 1, 1, 2., 0., 1., 0., 1},
    {"wrist radial deviator", 8, Gymnast::WristRadialDeviation, 1, -1, 2., 0., 1., 0., 1},
};

// §5.5 step 3: the single-leg hip extensors' passive torque at q_hip = -2.124
// rad is 80 % of the subject's 74.24 N m requirement.
constexpr double kHipPassiveFitAngle = -2.124;
constexpr double kHipPassiveFitTorque = 0.8 * 74.24;
// §5.6: eta per joint, and the lumbar extensor's strength at 57 deg total flexion.
const double kDampingEta[LiftMuscles::kJointCount] = {0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.4, 0.4, 0.4};
constexpr double kLumbarNormalisationAngle = 28.5 * M_PI / 180.;  // per joint

SubjectInformation subject() {
  SubjectInformation s;  // §2.1 (no effect for the Gymnast data set)
  s.gender = GenderSet::Male;
  s.ageGroup = AgeGroupSet::Young18To25;
  s.heightInMeters = 1.72;
  s.massInKg = 81.7;
  return s;
}

}  // namespace

const std::array<const char*, LiftMuscles::kJointCount>& LiftMuscles::jointNames() {
  static const std::array<const char*, kJointCount> names = {
      "hip", "knee", "ankle", "lumbar1", "lumbar2", "neck", "shoulder", "elbow", "wrist"};
  return names;
}

LiftMuscles::LiftMuscles(const LiftModel& model, double wrist_passive_scale)
    : dof_count_(model.dofCount()) {
  if (!(wrist_passive_scale >= 0.) || !std::isfinite(wrist_passive_scale)) {
    std::ostringstream msg;
    msg << "LiftMuscles: expected a finite wrist passive scale >= 0, got " << wrist_passive_scale;
    throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(msg.str());
  }
  joint_coordinates_ = model.coordinates().actuatedHumanJoints();
  for (const MtgRow& row : kRows) {
    Millard2016TorqueMuscle m(DataSet::Gymnast, subject(), row.gymnast_entry, 0., row.angle_sign,
                              row.torque_sign, row.name);
    if (row.passive_scale == kFitted)
      m.fitPassiveTorqueScale(kHipPassiveFitAngle, kHipPassiveFitTorque);  // single leg
    else
      m.setPassiveTorqueScale(row.joint == kWristJoint ? wrist_passive_scale : row.passive_scale);
    m.setMaximumConcentricJointAngularVelocity(row.omega_factor *
                                               m.getMaximumConcentricJointAngularVelocity());
    m.setMaximumActiveIsometricTorque(
        row.tau_override > 0. ? row.tau_override
                              : row.strength_factor * m.getMaximumActiveIsometricTorque());
    mtgs_.push_back({row.name, joint_coordinates_[row.joint], row.coordinate_factor, m});
  }
  // eq. 8: beta = eta (tau_ext + tau_flex) / (omega_ext + omega_flex).
  for (int j = 0; j < kJointCount; ++j) {
    const Millard2016TorqueMuscle& ext = mtgs_[2 * j].muscle;
    const Millard2016TorqueMuscle& flex = mtgs_[2 * j + 1].muscle;
    double tau_ext = ext.getMaximumActiveIsometricTorque();
    if (j == 3 || j == 4) {
      TorqueMuscleInfo info;
      ext.calcTorqueMuscleInfo(2. * kLumbarNormalisationAngle, 0., 1., info);
      tau_ext *= info.fiberActiveTorqueAngleMultiplier;
    }
    damping_[j] = kDampingEta[j] * (tau_ext + flex.getMaximumActiveIsometricTorque()) /
                  (std::fabs(ext.getMaximumConcentricJointAngularVelocity()) +
                   std::fabs(flex.getMaximumConcentricJointAngularVelocity()));
  }
}

void LiftMuscles::checkState(const VectorNd& q, const VectorNd& qdot, const char* function) const {
  if (q.size() != static_cast<Eigen::Index>(dof_count_) ||
      qdot.size() != static_cast<Eigen::Index>(dof_count_)) {
    std::ostringstream msg;
    msg << "LiftMuscles::" << function << ": expected q and qdot of size " << dof_count_ << ", got "
        << q.size() << " and " << qdot.size();
    throw RBDLSizeMismatchError(msg.str());
  }
}

double LiftMuscles::mtgTorque(int k, const VectorNd& q, const VectorNd& qdot,
                              double activation) const {
  const JointMtg& m = mtgs_.at(k);
  return m.muscle.calcJointTorque(m.coordinate_factor * q[m.coordinate],
                                  m.coordinate_factor * qdot[m.coordinate], activation);
}

VectorNd LiftMuscles::netJointTorques(const VectorNd& q, const VectorNd& qdot,
                                      const VectorNd& activations) const {
  return netJointTorqueDerivatives(q, qdot, activations).tau;
}

JointTorqueDerivatives LiftMuscles::netJointTorqueDerivatives(const VectorNd& q,
                                                              const VectorNd& qdot,
                                                              const VectorNd& activations) const {
  checkState(q, qdot, "netJointTorques");
  if (activations.size() != kMtgCount) {
    std::ostringstream msg;
    msg << "LiftMuscles::netJointTorques: expected " << kMtgCount << " activations, got "
        << activations.size();
    throw RBDLSizeMismatchError(msg.str());
  }
  JointTorqueDerivatives d;
  d.tau = VectorNd::Zero(dof_count_);
  d.dtau_dq = VectorNd::Zero(dof_count_);
  d.dtau_dqdot = VectorNd::Zero(dof_count_);
  d.dtau_dactivation = VectorNd::Zero(kMtgCount);
  TorqueMuscleInfo info;
  for (int k = 0; k < kMtgCount; ++k) {
    const JointMtg& m = mtgs_[static_cast<size_t>(k)];
    const int i = m.coordinate;
    const double c = m.coordinate_factor;
    m.muscle.calcTorqueMuscleInfo(c * q[i], c * qdot[i], activations[k], info);
    d.tau[i] += info.jointTorque;
    d.dtau_dq[i] += c * info.DjointTorque_DjointAngle;
    d.dtau_dqdot[i] += c * info.DjointTorque_DjointAngularVelocity;
    d.dtau_dactivation[k] = info.DjointTorque_Dactivation;
  }
  for (int j = 0; j < kJointCount; ++j) {
    const int i = joint_coordinates_[j];
    d.tau[i] -= damping_[j] * qdot[i];
    d.dtau_dqdot[i] -= damping_[j];
  }
  return d;
}

VectorNd LiftMuscles::activationsFor(const VectorNd& q, const VectorNd& qdot,
                                     const VectorNd& tau) const {
  checkState(q, qdot, "activationsFor");
  if (tau.size() != static_cast<Eigen::Index>(dof_count_)) {
    std::ostringstream msg;
    msg << "LiftMuscles::activationsFor: expected tau of size " << dof_count_ << ", got "
        << tau.size();
    throw RBDLSizeMismatchError(msg.str());
  }
  VectorNd a = VectorNd::Zero(kMtgCount);
  for (int j = 0; j < kJointCount; ++j) {
    const int i = joint_coordinates_[j];
    const double passive_ext = mtgTorque(2 * j, q, qdot, 0.);
    const double passive_flex = mtgTorque(2 * j + 1, q, qdot, 0.);
    const double still_needed = tau[i] + damping_[j] * qdot[i] - passive_ext - passive_flex;
    const int agonist =
        still_needed * mtgs_[2 * j].muscle.getJointTorqueSign() >= 0. ? 2 * j : 2 * j + 1;
    const JointMtg& m = mtgs_[agonist];
    const double antagonist_passive = agonist == 2 * j ? passive_flex : passive_ext;
    TorqueMuscleSummary summary;
    m.muscle.calcActivation(m.coordinate_factor * q[i], m.coordinate_factor * qdot[i],
                            tau[i] + damping_[j] * qdot[i] - antagonist_passive, summary);
    // Outside the active range (t_A t_V = 0) no activation produces the torque.
    a[agonist] = std::isfinite(summary.activation) ? std::max(0., summary.activation)
                                                   : std::numeric_limits<double>::infinity();
  }
  return a;
}

}  // namespace lift
}  // namespace sinew
