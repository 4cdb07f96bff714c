/// @file
/// The Millard 2016 rigid-tendon muscle torque generator (RBDL 3.3
/// Millard2016TorqueMuscle.h). Torque law (lift-model.md §5.1):
///   tau_fiber = tau_iso (a t_A(theta_A) t_V(w) + t_P(theta - Delta_P) (1 - beta w)),
///   tau_joint = s_tau tau_fiber,
/// with fiber angle theta = s_theta (q - q_offset), fiber angular velocity
/// omega = s_tau qdot (positive when concentric), w = omega / omega_max and
/// theta_A = (theta - theta*_A) / s_A + theta*_A. Each curve can be blended
/// towards a constant by its blending variable in [0, 1] (t_A towards 1,
/// t_P towards 0, t_V towards t_V(-1)). Angles in rad, angular velocities in
/// rad/s, torques in N m.
#ifndef RBDL_MILLARD2016TORQUEMUSCLE_H
#define RBDL_MILLARD2016TORQUEMUSCLE_H

#include <string>

#include <rbdl/addons/geometry/SmoothSegmentedFunction.h>
#include <rbdl/rbdl_math.h>

namespace RigidBodyDynamics {
namespace Addons {
namespace Muscle {

/// The datasets of muscle parameters (RBDL's enum wrapper).
const static struct DataSet {
  /// Anderson 2007 (hip, knee, ankle; scaled by subject) or the whole-body Gymnast set.
  enum item { Anderson2007 = 0, Gymnast, Last };
  const static char* names[];  ///< Name of each item.
  DataSet() {}                 ///< The wrapper object.
} DataSet;

/// Sex of the subject (RBDL's enum wrapper).
const static struct GenderSet {
  enum item { Male = 0, Female, Last };  ///< The values.
  const static char* names[];            ///< Name of each item.
  GenderSet() {}                         ///< The wrapper object.
} GenderSet;

/// Age group of the subject (RBDL's enum wrapper).
const static struct AgeGroupSet {
  enum item { Young18To25 = 0, Middle55To65, SeniorOver65, Last };  ///< The values.
  const static char* names[];                                       ///< Name of each item.
  AgeGroupSet() {}                                                  ///< The wrapper object.
} AgeGroupSet;

/// Joint and direction of every torque generator of the datasets (RBDL's enum wrapper).
const static struct JointTorqueSet {
  /// The values (UnitExtensor and UnitFlexor: tau_iso = 1 N m, omega_max = 1 rad/s).
  enum item {
    HipExtension = 0,
    HipFlexion,
    KneeExtension,
    KneeFlexion,
    AnkleExtension,
    AnkleFlexion,
    ElbowExtension,
    ElbowFlexion,
    ShoulderExtension,
    ShoulderFlexion,
    WristExtension,
    WristFlexion,
    ShoulderHorizontalAdduction,
    ShoulderHorizontalAbduction,
    ShoulderInternalRotation,
    ShoulderExternalRotation,
    WristUlnarDeviation,
    WristRadialDeviation,
    WristPronation,
    WristSupination,
    LumbarExtension,
    LumbarFlexion,
    UnitExtensor,
    UnitFlexor,
    Last
  };
  const static char* names[];  ///< Name of each item.
  JointTorqueSet() {}          ///< The wrapper object.
} JointTorqueSet;

/// What the Anderson 2007 dataset covers (36 rows: 6 joint torques x sex x age).
const static struct Anderson2007 {
  /// Sexes of the dataset.
  enum Gender { Male = GenderSet::Male, Female = GenderSet::Female, LastGender };
  /// Age groups of the dataset.
  enum AgeGroup {
    Young18To25 = AgeGroupSet::Young18To25,
    Middle55To65 = AgeGroupSet::Middle55To65,
    SeniorOver65 = AgeGroupSet::SeniorOver65,
    LastAgeGroup
  };
  /// Joint torques of the dataset.
  enum JointTorque {
    HipExtension = JointTorqueSet::HipExtension,
    HipFlexion = JointTorqueSet::HipFlexion,
    KneeExtension = JointTorqueSet::KneeExtension,
    KneeFlexion = JointTorqueSet::KneeFlexion,
    AnkleExtension = JointTorqueSet::AnkleExtension,
    AnkleFlexion = JointTorqueSet::AnkleFlexion,
    LastJointTorque
  };
  const static char* GenderNames[];       ///< Name of each Gender.
  const static char* AgeGroupNames[];     ///< Name of each AgeGroup.
  const static char* JointTorqueNames[];  ///< Name of each JointTorque.
  Anderson2007() {}                       ///< The wrapper object.
} Anderson2007;

/// What the Gymnast dataset covers (24 rows, male 18 to 25, not scaled by subject).
const static struct Gymnast {
  enum Gender { Male = GenderSet::Male, LastGender };                      ///< Sexes.
  enum AgeGroup { Young18To25 = AgeGroupSet::Young18To25, LastAgeGroup };  ///< Age groups.
  /// Columns of a row: tau_max (N m), omega_max (rad/s), angle at t_A = 1
  /// (rad), active width sigma (rad), t_V at the maximum eccentric velocity,
  /// t_V at half the maximum concentric velocity, passive angles at t_P = 0
  /// and t_P = 1 (rad).
  enum TableIndex {
    TauMax = 0,
    OmegaMax,
    ActiveAngleAtOneNormTorque,
    ActiveAngularStandardDeviation,
    TvAtMaxEccentricVelocity,
    TvAtHalfMaxConcentricVelocity,
    PassiveAngleAtZeroTorque,
    PassiveAngleAtOneNormTorque,
    LastTableIndex
  };
  enum JointTorque {
    HipExtension = JointTorqueSet::HipExtension,
    HipFlexion = JointTorqueSet::HipFlexion,
    KneeExtension = JointTorqueSet::KneeExtension,
    KneeFlexion = JointTorqueSet::KneeFlexion,
    AnkleExtension = JointTorqueSet::AnkleExtension,
    AnkleFlexion = JointTorqueSet::AnkleFlexion,
    ElbowExtension = JointTorqueSet::ElbowExtension,
    ElbowFlexion = JointTorqueSet::ElbowFlexion,
    ShoulderExtension = JointTorqueSet::ShoulderExtension,
    ShoulderFlexion = JointTorqueSet::ShoulderFlexion,
    WristExtension = JointTorqueSet::WristExtension,
    WristFlexion = JointTorqueSet::WristFlexion,
    ShoulderHorizontalAdduction = JointTorqueSet::ShoulderHorizontalAdduction,
    ShoulderHorizontalAbduction = JointTorqueSet::ShoulderHorizontalAbduction,
    ShoulderInternalRotation = JointTorqueSet::ShoulderInternalRotation,
    ShoulderExternalRotation = JointTorqueSet::ShoulderExternalRotation,
    WristUlnarDeviation = JointTorqueSet::WristUlnarDeviation,
    WristRadialDeviation = JointTorqueSet::WristRadialDeviation,
    WristPronation = JointTorqueSet::WristPronation,
    WristSupination = JointTorqueSet::WristSupination,
    LumbarExtension = JointTorqueSet::LumbarExtension,
    LumbarFlexion = JointTorqueSet::LumbarFlexion,
    UnitExtensor = JointTorqueSet::UnitExtensor,
    UnitFlexor = JointTorqueSet::UnitFlexor,
    LastJointTorque
  };
  const static char* GenderNames[];       ///< Name of each Gender.
  const static char* AgeGroupNames[];     ///< Name of each AgeGroup.
  const static char* JointTorqueNames[];  ///< Name of each JointTorque.
  Gymnast() {}                            ///< The wrapper object.
} Gymnast;

/// Subject data for the datasets that scale with body size (Anderson2007).
struct SubjectInformation {
  GenderSet::item gender;      ///< Sex (selects the dataset row).
  AgeGroupSet::item ageGroup;  ///< Age group (selects the dataset row).
  double heightInMeters;       ///< Height (m, > 0).
  double massInKg;             ///< Mass (kg, > 0).
};

/// The torque, its parts and the curve values of one evaluation.
struct TorqueMuscleSummary {
  double fiberAngle;                            ///< rad
  double fiberAngularVelocity;                  ///< rad/s, positive when concentric
  double activation;                            ///< [0, 1]
  double fiberPassiveTorqueAngleMultiplier;     ///< t_P
  double fiberActiveTorqueAngleMultiplier;      ///< t_A
  double fiberTorqueAngularVelocityMultiplier;  ///< t_V
  double fiberNormalizedDampingTorque;          ///< t_B = -beta t_P w
  double fiberTorque;                           ///< N m
  double jointTorque;                           ///< N m
  TorqueMuscleSummary();                        ///< Every field NaN.
};

/// Everything about one evaluation, with the analytic first derivatives.
struct TorqueMuscleInfo {
  double jointAngle;            ///< q (rad)
  double jointAngularVelocity;  ///< qdot (rad/s)
  double fiberAngle;            ///< theta = s_theta (q - q_offset) (rad)
  double fiberAngularVelocity;  ///< omega = s_tau qdot (rad/s), positive when concentric
  double fiberPassiveTorqueAngleMultiplier;                        ///< t_P
  double DfiberPassiveTorqueAngleMultiplier_DblendingVariable;     ///< dt_P / dlambda_P
  double DfiberPassiveTorqueAngleMultiplier_DangleOffset;          ///< dt_P / dDelta_P (1/rad)
  double fiberActiveTorqueAngleMultiplier;                         ///< t_A
  double DfiberActiveTorqueAngleMultiplier_DblendingVariable;      ///< dt_A / dlambda_A
  double fiberTorqueAngularVelocityMultiplier;                     ///< t_V
  double DfiberTorqueAngularVelocityMultiplier_DblendingVariable;  ///< dt_V / dlambda_V
  double activation;                                               ///< a
  double fiberActiveTorque;                                        ///< tau_iso a t_A t_V (N m)
  double fiberPassiveTorque;                                       ///< tau_iso (t_P + t_B) (N m)
  double fiberPassiveElasticTorque;                                ///< tau_iso t_P (N m)
  double fiberDampingTorque;                                       ///< tau_iso t_B (N m)
  double fiberNormDampingTorque;                                   ///< t_B = -beta t_P w
  double fiberTorque;                                              ///< active + passive (N m)
  double jointTorque;                                              ///< s_tau fiberTorque (N m)
  double fiberStiffness;                      ///< dfiberTorque / dtheta (N m/rad)
  double jointStiffness;                      ///< djointTorque / dq at constant qdot (N m/rad)
  double fiberActivePower;                    ///< fiberActiveTorque omega (W)
  double fiberPassivePower;                   ///< fiberPassiveTorque omega (W)
  double fiberPower;                          ///< fiberTorque omega (W)
  double jointPower;                          ///< jointTorque qdot (W)
  double DjointTorque_Dactivation;            ///< N m
  double DjointTorque_DjointAngle;            ///< N m/rad
  double DjointTorque_DjointAngularVelocity;  ///< N m s/rad
  double DjointTorque_DactiveTorqueAngleBlendingVariable;      ///< N m
  double DjointTorque_DpassiveTorqueAngleBlendingVariable;     ///< N m
  double DjointTorque_DtorqueAngularVelocityBlendingVariable;  ///< N m
  double DjointTorque_DmaximumIsometricTorque;                 ///< dimensionless
  double DjointTorque_DpassiveTorqueAngleCurveAngleOffset;     ///< N m/rad
  double DjointTorque_DactiveTorqueAngleAngleScaling;          ///< N m
  double DjointTorque_DmaximumAngularVelocity;                 ///< N m s/rad
  /// RBDL's 23 second derivatives of the joint torque (and of the passive
  /// multiplier) in RBDL's layout: entries 0-9 in (lambda_A, lambda_V,
  /// lambda_P, offset), 10-12 of t_P in (lambda_P, offset), 13-22 in (s_A,
  /// omega_max, lambda_P, offset); N m per unit of each variable.
  /// Millard2016TorqueMuscle::calcTorqueMuscleInfo sizes and fills it.
  RigidBodyDynamics::Math::VectorNd fittingInfo;
  TorqueMuscleInfo();  ///< Every scalar field NaN.
};

/// Parameters found by fitting a muscle to data (see setFittedParameters).
struct TorqueMuscleParameterFittingData {
  /// Sample with the largest activation (among the samples of the muscle's sign).
  unsigned int indexAtMaximumActivation;
  /// Sample with the smallest activation (among the samples of the muscle's sign).
  unsigned int indexAtMinimumActivation;
  unsigned int indexAtMaxPassiveTorqueAngleMultiplier;  ///< Sample with the largest t_P.
  bool isTorqueMuscleActive;                  ///< False if no sample has the muscle's torque sign.
  double activeTorqueAngleBlendingVariable;   ///< lambda_A (unchanged by the fit)
  double passiveTorqueAngleBlendingVariable;  ///< fitted lambda_P
  double torqueVelocityBlendingVariable;      ///< lambda_V (unchanged by the fit)
  double passiveTorqueAngleCurveOffset;       ///< fitted Delta_P (rad)
  double maximumActiveIsometricTorque;        ///< fitted tau_iso (N m)
  double maximumAngularVelocity;              ///< fitted omega_max (rad/s)
  double activeTorqueAngleAngleScaling;       ///< fitted s_A
  double activeTorqueAngleAtOneNormTorque;    ///< joint angle of the active peak (rad)
  /// TorqueMuscleSummary at indexAtMinimumActivation, in the order of its
  /// fields (fiberAngle, ..., jointTorque).
  double summaryDataAtMinimumActivation[9];
  bool fittingConverged;               ///< True if the solver succeeded and every constraint holds.
  TorqueMuscleParameterFittingData();  ///< Unconverged, values NaN.
};

/// A rigid-tendon muscle torque generator for one joint and direction.
class RBDL_ADDON_DLLAPI Millard2016TorqueMuscle {
 public:
  /// A muscle without dataset (RBDL's default constructor); evaluating it
  /// throws RBDLInvalidParameterError.
  Millard2016TorqueMuscle();
  /// A muscle from a dataset row. The offset and the two signs map the joint
  /// angle and torque of the model onto the dataset's conventions. Throws
  /// RBDLError for a missing dataset row, a sign other than +-1 or
  /// non-positive mass/height.
  /// @param dataSet DataSet::Anderson2007 or DataSet::Gymnast
  /// @param subjectInfo sex, age group, height (m) and mass (kg)
  /// @param jointTorque a JointTorqueSet value
  /// @param jointAngleOffsetRelativeToDoxygenFigures q_offset (rad)
  /// @param signOfJointAngleRelativeToDoxygenFigures s_theta (+1 or -1)
  /// @param signOfJointTorqueToDoxygenFigures s_tau (+1 or -1)
  /// @param name name for messages and files
  Millard2016TorqueMuscle(DataSet::item dataSet, const SubjectInformation& subjectInfo,
                          int jointTorque, double jointAngleOffsetRelativeToDoxygenFigures,
                          double signOfJointAngleRelativeToDoxygenFigures,
                          double signOfJointTorqueToDoxygenFigures, const std::string& name);

  /// Joint torque (N m) at joint angle (rad), angular velocity (rad/s) and
  /// activation in [0, 1] (to within 0.01, for optimisers that relax their
  /// bounds or hold them to a QP tolerance). Throws RBDLInvalidParameterError
  /// for an activation outside it
  /// or a non-finite argument.
  double calcJointTorque(double jointAngle, double jointAngularVelocity, double activation) const;
  /// The activation that produces jointTorque (N m, finite), not clamped to
  /// [0, 1]: a torque beyond the muscle's strength gives an activation above 1.
  void calcActivation(double jointAngle, double jointAngularVelocity, double jointTorque,
                      TorqueMuscleSummary& updTorqueMuscleSummaryStruct) const;
  /// jointTorque / calcJointTorque(jointAngle, jointAngularVelocity, activation).
  double calcMaximumActiveIsometricTorqueScalingFactor(double jointAngle,
                                                       double jointAngularVelocity,
                                                       double activation, double jointTorque) const;
  /// Torque, its parts, curve values and analytic first derivatives at joint
  /// angle (rad), angular velocity (rad/s) and activation (in [0, 1], as for
  /// calcJointTorque).
  void calcTorqueMuscleInfo(double jointAngle, double jointAngularVelocity, double activation,
                            TorqueMuscleInfo& updTorqueMuscleInfoStruct) const;

  double getJointTorqueSign() const;               ///< s_tau
  double getJointAngleSign() const;                ///< s_theta
  double getJointAngleOffset() const;              ///< q_offset (rad)
  double getMaximumActiveIsometricTorque() const;  ///< tau_iso (N m)
  /// Joint angle (rad) at the peak of the active torque-angle curve.
  double getJointAngleAtMaximumActiveIsometricTorque() const;
  /// Width (rad) of the active curve's domain divided by the angle scaling s_A.
  double getActiveTorqueAngleCurveWidth() const;
  /// Joint angle (rad) where t_P = 1 (NaN if the passive curve never reaches 1).
  double getJointAngleAtOneNormalizedPassiveIsometricTorque() const;
  /// Joint angle (rad) where the passive curve becomes zero (NaN if it has no zero end).
  double getJointAngleAtSmallestNormalizedPassiveIsometricTorque() const;
  /// s_tau omega_max (RBDL: negative for s_tau = -1).
  double getMaximumConcentricJointAngularVelocity() const;
  double getPassiveTorqueScale() const;            ///< Scale of the passive curve (default 1).
  double getPassiveCurveAngleOffset() const;       ///< Delta_P (rad)
  double getNormalizedDampingCoefficient() const;  ///< beta (default 0.1)
  /// Sets beta (>= 0).
  void setNormalizedDampingCoefficient(double beta);
  /// Scales the passive curve (>= 0).
  void setPassiveTorqueScale(double passiveTorqueScale);
  /// Sets Delta_P (rad).
  void setPassiveCurveAngleOffset(double passiveCurveAngleOffsetVal);
  /// t_V at half the maximum concentric velocity.
  double getTorqueVelocityMultiplierAtHalfOmegaMax() const;
  /// Sets t_V(0.5) (Gymnast only; RBDLError for Anderson2007, whose curve c4..c6 fix).
  void setTorqueVelocityMultiplierAtHalfOmegaMax(double tvAtHalfOmegaMax);
  /// Scales the passive curve so that the passive torque at jointAngle is passiveFiberTorque.
  void fitPassiveTorqueScale(double jointAngle, double passiveFiberTorque);
  /// Shifts the passive curve so that the passive torque at jointAngle is passiveFiberTorque.
  void fitPassiveCurveAngleOffset(double jointAngle, double passiveFiberTorque);
  /// Sets tau_iso (N m, > 0), replacing the dataset's value.
  void setMaximumActiveIsometricTorque(double maxIsometricTorque);
  /// Sets omega_max (rad/s; its magnitude is used), replacing the dataset's value.
  void setMaximumConcentricJointAngularVelocity(double maxAngularVelocity);
  /// The unblended active torque-angle curve t_A(theta_A).
  const RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction& getActiveTorqueAngleCurve()
      const;
  /// The unblended passive torque-angle curve (scaled by the passive torque scale).
  const RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction& getPassiveTorqueAngleCurve()
      const;
  /// The unblended torque-velocity curve t_V(w).
  const RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction&
  getTorqueAngularVelocityCurve() const;
  double getActiveTorqueAngleCurveBlendingVariable() const;      ///< lambda_A
  double getPassiveTorqueAngleCurveBlendingVariable() const;     ///< lambda_P
  double getTorqueAngularVelocityCurveBlendingVariable() const;  ///< lambda_V
  /// Sets lambda_A in [0, 1].
  void setActiveTorqueAngleCurveBlendingVariable(double blendingVariable);
  /// Sets lambda_P in [0, 1].
  void setPassiveTorqueAngleCurveBlendingVariable(double blendingVariable);
  /// Sets lambda_V in [0, 1].
  void setTorqueAngularVelocityCurveBlendingVariable(double blendingVariable);
  double getActiveTorqueAngleCurveAngleScaling() const;  ///< s_A (default 1)
  /// Sets s_A (> 0): widens the active curve about its peak.
  void setActiveTorqueAngleCurveAngleScaling(double angleScaling);
  /// Applies the result of TorqueMuscleFittingToolkit::fitTorqueMuscleParameters
  /// (RBDLInvalidParameterError if that fit did not converge).
  void setFittedParameters(const TorqueMuscleParameterFittingData& fittedParameters);
  /// Writes a torque-angle sweep and a torque-velocity sweep as CSV files.
  void printJointTorqueProfileToFile(const std::string& path,
                                     const std::string& fileNameWithoutExtension,
                                     int numberOfSamplePoints);
  std::string getName();                  ///< The muscle's name.
  void setName(std::string& name);        ///< Renames the muscle.
  DataSet::item getDataSet();             ///< Its dataset.
  GenderSet::item getGender();            ///< The subject's sex.
  AgeGroupSet::item getAgeGroup();        ///< The subject's age group.
  JointTorqueSet::item getJointTorque();  ///< Its joint torque (dataset row).
  double getSubjectMass();                ///< kg
  double getSubjectHeight();              ///< m

 private:
  void updateTorqueMuscleCurves() const;
  void ensureCurves() const;
  double calcFiberAngle(double jointAngle) const;
  double calcJointAngle(double fiberAngle) const;
  double calcFiberAngularVelocity(double jointAngularVelocity) const;
  double calcJointAngularVelocity(double fiberAngularVelocity) const;
  void updTorqueMuscleInfo(double activation, double jointAngle, double jointAngularVelocity,
                           TorqueMuscleInfo& info) const;

  // Curves and derived angles are rebuilt lazily after a setter.
  mutable bool mMuscleCurvesAreDirty;
  mutable RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction mTaCurve, mTpCurve, mTvCurve;
  mutable double mTvLambdaMax;
  mutable double mAngleAtOneNormPassiveTorque, mAngleAtSmallestNormPassiveTorque;
  mutable double mMaxActiveIsometricTorque, mOmegaMax, mTorqueVelocityMultiplierAtHalfOmegaMax;
  mutable double mAngleAtOneNormActiveTorque;
  double mTaLambda, mTpLambda, mTvLambda;
  RigidBodyDynamics::Math::VectorNd mAnderson2007c1c2c3c4c5c6, mAnderson2007b1k1b2k2,
      mGymnastParams;
  DataSet::item mDataSet;
  GenderSet::item mGender;
  AgeGroupSet::item mAgeGroup;
  JointTorqueSet::item mJointTorque;
  bool mUseTabularOmegaMax, mUseTabularMaxActiveIsometricTorque,
      mUseTabularTorqueVelocityMultiplierAtHalfOmegaMax;
  double mUserMaxActiveIsometricTorque, mUserOmegaMax, mUserTorqueVelocityMultiplierAtHalfOmegaMax;
  double mTaAngleScaling, mPassiveTorqueScale, mPassiveCurveAngleOffset, mBetaMax;
  double mSubjectHeightInMeters, mSubjectMassInKg;
  double mSignOfJointAngle, mSignOfJointTorque, mAngleOffset;
  std::string mMuscleName;
};

}  // namespace Muscle
}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
