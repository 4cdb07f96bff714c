/// @file
/// Contact constraints (RBDL 3.3 Constraint_Contact.h): a body point that
/// does not accelerate along up to three orthogonal unit normals given in
/// base coordinates (a point on the ground).
#ifndef RBDL_CONTACT_CONSTRAINT_H
#define RBDL_CONTACT_CONSTRAINT_H

#include "rbdl/Constraint.h"
#include "rbdl/Kinematics.h"

namespace RigidBodyDynamics {

/// A body point that does not accelerate along one to three orthogonal unit
/// normals (base coordinates); row i is n_i^T J_p, with multiplier lambda_i
/// the force along n_i that the ground applies to the body at the point.
class RBDL_DLLAPI ContactConstraint : public DataConstraint {
 public:
  /// A contact without body (one row, no normal); use the other constructor.
  ContactConstraint();
  /// A one-row contact; further normals with appendNormalVector. Throws
  /// RBDLInvalidParameterError for a non-unit normal or a non-finite point.
  /// @param bodyId body of the contact point (movable or fixed)
  /// @param bodyPoint contact point (m, body coordinates)
  /// @param groundConstraintNormalVectors unit normal (base coordinates)
  /// @param contactConstraintName name (may be NULL)
  /// @param userDefinedId user id (std::numeric_limits<unsigned int>::max() for none)
  /// @param enableBaumgarteStabilization add the Baumgarte terms to gamma
  /// @param stabilizationTimeConstant Baumgarte time constant (s), alpha = beta = 1 / it
  /// @param velocityLevelConstraint the row reports a velocity error
  ContactConstraint(const unsigned int bodyId, const Math::Vector3d& bodyPoint,
                    const Math::Vector3d& groundConstraintNormalVectors,
                    const char* contactConstraintName = NULL,
                    unsigned int userDefinedId = std::numeric_limits<unsigned int>::max(),
                    bool enableBaumgarteStabilization = false,
                    double stabilizationTimeConstant = 0.1, bool velocityLevelConstraint = true);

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

  /// The unit normals (base coordinates), one per row.
  const std::vector<Math::Vector3d>& getConstraintNormalVectors() { return T; }
  /// Adds a row: a further unit normal, orthogonal to the others (at most 3).
  void appendNormalVector(const Math::Vector3d& normal, bool velocityLevelConstraint = true);

  /// Classical acceleration (base coordinates) of the contact point for
  /// QDDot, written to the entries row to row + size - 1 of pointAccelerationSysUpd.
  void calcPointAccelerations(Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot,
                              const Math::VectorNd& QDDot,
                              std::vector<Math::Vector3d>& pointAccelerationSysUpd,
                              bool updateKinematics = false);
  /// Classical acceleration (m/s^2, base coordinates) of the contact point for QDDot.
  void calcPointAccelerations(Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot,
                              const Math::VectorNd& QDDot, Math::Vector3d& pointAccelerationUpd,
                              bool updateKinematics = false);
  /// Normal components of the point accelerations: ddErr[row + i] = n_i^T a[row + i].
  void calcPointAccelerationError(const std::vector<Math::Vector3d>& pointAccelerationsSys,
                                  Math::VectorNd& ddErrSysUpd);
  /// Spatial force (base coordinates, at the base origin) of a unit force -n_i
  /// at the contact point, for each row.
  void calcPointForceJacobian(Model& model, const Math::VectorNd& Q, ConstraintCache& cache,
                              std::vector<Math::SpatialVector>& fExtSysUpd,
                              bool updateKinematics = false);

 private:
  std::vector<Math::Vector3d> T;
  Math::Vector3d groundPoint;
};

}  // namespace RigidBodyDynamics

#endif
