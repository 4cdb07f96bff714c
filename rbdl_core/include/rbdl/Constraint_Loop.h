/// @file
/// Loop constraints (RBDL 3.3 Constraint_Loop.h).
#ifndef RBDL_LOOP_CONSTRAINT_H
#define RBDL_LOOP_CONSTRAINT_H

#include "rbdl/Constraint.h"
#include "rbdl/Kinematics.h"

namespace RigidBodyDynamics {

/// How a loop constraint carries its axes [w; v] (P coordinates) into base
/// coordinates (a Sinew addition; see @ref cs_loop_axes).
enum class LoopAxisConvention {
  /// RBDL 3.3.1's, the default: a = [E w; E (v - r x w)] with E the rotation
  /// from P to base coordinates and r the origin of P (base coordinates, m),
  /// and RBDL's velocity-product term crossm(V_P, a) in gamma.
  RBDL,
  /// The axes fixed in P: a = [E w; E v], whose rate is [w_P x E w; w_P x E v].
  /// Each multiplier is then the component along a P axis of the wrench on S
  /// at its origin, and the velocity error of a row is the rate of its
  /// position error at a closed configuration.
  FixedInPredecessor
};

/// Loop constraint between a frame P on the predecessor body and a frame S on
/// the successor body: the relative spatial velocity of S with respect to P
/// along each constraint axis (given in P coordinates) is zero.
///
/// Frames (RBDL's convention): X.r is the frame origin in body coordinates
/// and X.E rotates frame coordinates into body coordinates. Row i is
/// a_i . (V_S - V_P) with V_P, V_S the 6D velocities of the frame origins in
/// base coordinates and a_i = [E w_i; E (v_i - r x w_i)] the axis [w_i; v_i]
/// carried into base coordinates as RBDL 3.3.1 carries it (E: P to base
/// rotation, r: origin of P in base coordinates, m; setAxisConvention chooses
/// the axes fixed in P instead). The constraint applies
/// the wrench sum_i lambda_i a_i (N m, N; base coordinates) to the successor at
/// the origin of S and its opposite to the predecessor at the origin of P; see
/// @ref cs_loop_axes and @ref conventions.
class RBDL_DLLAPI LoopConstraint : public DataConstraint {
 public:
  /// A loop constraint without bodies or rows; use the other constructor.
  LoopConstraint();
  /// A one-row loop constraint; further axes with appendConstraintAxis.
  /// Throws RBDLInvalidParameterError for a non-unit axis.
  /// @param bodyIdPredecessor body of frame P
  /// @param bodyIdSuccessor body of frame S
  /// @param XPredecessor frame P on the predecessor (see the class description)
  /// @param XSuccessor frame S on the successor
  /// @param constraintAxisInPredessor unit spatial axis [angular; linear] in P coordinates
  /// @param enableBaumgarteStabilization add the Baumgarte terms to gamma
  /// @param stabilizationTimeConstant Baumgarte time constant (s)
  /// @param loopConstraintName name (may be NULL)
  /// @param userDefinedId user id (std::numeric_limits<unsigned int>::max() for none)
  /// @param positionLevelConstraint the row reports a position error
  /// @param velocityLevelConstraint the row reports a velocity error
  LoopConstraint(const unsigned int bodyIdPredecessor, const unsigned int bodyIdSuccessor,
                 const Math::SpatialTransform& XPredecessor,
                 const Math::SpatialTransform& XSuccessor,
                 const Math::SpatialVector& constraintAxisInPredessor,
                 bool enableBaumgarteStabilization = false, double stabilizationTimeConstant = 0.1,
                 const char* loopConstraintName = NULL,
                 unsigned int userDefinedId = std::numeric_limits<unsigned int>::max(),
                 bool positionLevelConstraint = true, bool velocityLevelConstraint = true);

  void bind(const Model& model) override;
  void calcConstraintJacobianData(const Model& model, Data& data, const double time,
                                  const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                  Math::MatrixNd& GSysOutput, ConstraintCache& cache,
                                  bool updateKinematics) override;
  void calcGammaData(const Model& model, Data& data, const double time, const Math::VectorNd& Q,
                     const Math::VectorNd& QDot, const Math::MatrixNd& GSys,
                     Math::VectorNd& gammaSysOutput, ConstraintCache& cache,
                     bool updateKinematics) override;
  void calcPositionErrorData(const Model& model, Data& data, const double time,
                             const Math::VectorNd& Q, Math::VectorNd& errSysOutput,
                             ConstraintCache& cache, bool updateKinematics) override;
  void calcVelocityErrorData(const Model& model, Data& data, const double time,
                             const Math::VectorNd& Q, const Math::VectorNd& QDot,
                             const Math::MatrixNd& GSys, Math::VectorNd& derrSysOutput,
                             ConstraintCache& cache, bool updateKinematics) override;
  void calcDerivativesData(const Model& model, Data& data, const double time,
                           const Math::VectorNd& Q, const Math::VectorNd& QDot,
                           const Math::VectorNd& QDDot,
                           const Math::VectorNd& LagrangeMultipliersSys, ConstraintDerivatives& out,
                           ConstraintCache& cache) override;
  void calcConstraintForcesData(const Model& model, Data& data, const double time,
                                const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                const Math::MatrixNd& GSys,
                                const Math::VectorNd& LagrangeMultipliersSys,
                                std::vector<unsigned int>& constraintBodiesOutput,
                                std::vector<Math::SpatialTransform>& constraintBodyFramesOutput,
                                std::vector<Math::SpatialVector>& constraintForcesOutput,
                                ConstraintCache& cache, bool resolveAllInRootFrame,
                                bool updateKinematics) override;

  /// Chooses how the axes enter base coordinates (default LoopAxisConvention::RBDL);
  /// call it before ConstraintSet::Bind, for all rows of the group.
  void setAxisConvention(LoopAxisConvention convention) { axisConvention = convention; }
  /// The convention in use.
  LoopAxisConvention getAxisConvention() const { return axisConvention; }

  /// The constraint axes (P coordinates), one per row.
  const std::vector<Math::SpatialVector>& getConstraintAxes() { return T; }
  /// Adds a row: a further unit axis, orthogonal to the others (at most 6).
  void appendConstraintAxis(const Math::SpatialVector& constraintAxis,
                            bool positionLevelConstraint = true,
                            bool velocityLevelConstraint = true);

 private:
  /// World placement of P and S: E rotates frame coordinates into base
  /// coordinates, r is the frame origin in base coordinates.
  void framesInBase(const Model& model, Data& data, const Math::VectorNd& Q, bool updateKinematics,
                    Math::SpatialTransform& P, Math::SpatialTransform& S) const;
  /// An axis in base coordinates (see LoopAxisConvention).
  Math::SpatialVector axisInBase(const Math::SpatialTransform& P,
                                 const Math::SpatialVector& axis) const;
  /// d axisInBase / d q_j for column [w_j; v_j] of P's 6D point Jacobian.
  Math::SpatialVector axisChange(const Math::SpatialTransform& P, const Math::SpatialVector& axis,
                                 const Math::SpatialVector& a,
                                 const Math::SpatialVector& jacobianColumn) const;
  /// The rate of axis a for a 6D point velocity V of P (linear in V).
  Math::SpatialVector axisRate(const Math::SpatialVector& V, const Math::SpatialVector& a) const;
  std::vector<Math::SpatialVector> T;
  LoopAxisConvention axisConvention = LoopAxisConvention::RBDL;
};

}  // namespace RigidBodyDynamics

#endif
