/// @file
/// Loop constraints (RBDL 3.3 Constraint_Loop.h).
#ifndef RBDL_LOOP_CONSTRAINT_H
#define RBDL_LOOP_CONSTRAINT_H

#include "rbdl/Constraint.h"
#include "rbdl/Kinematics.h"

namespace RigidBodyDynamics {

/// Loop constraint between a frame P on the predecessor body and a frame S on
/// the successor body: the relative spatial velocity of S with respect to P
/// along each constraint axis (given in P coordinates) is zero.
///
/// Frames (RBDL's convention): X.r is the frame origin in body coordinates
/// and X.E rotates frame coordinates into body coordinates. Row i is
/// a_i . (V_S - V_P) with V_P, V_S the 6D velocities of the frame origins in
/// base coordinates and a_i = [E w_i; E (v_i - r x w_i)] the axis [w_i; v_i]
/// carried into base coordinates as RBDL 3.3.1 carries it (E: P to base
/// rotation, r: origin of P in base coordinates, m). The constraint applies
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
  std::vector<Math::SpatialVector> T;
};

}  // namespace RigidBodyDynamics

#endif
