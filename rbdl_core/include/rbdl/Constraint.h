/// @file
/// The constraint base class (RBDL 3.3 Constraint.h).
///
/// A constraint contributes rows to the system Jacobian G, to gamma (the
/// velocity-product part of the constraint acceleration, with G qdd = gamma),
/// to the position and velocity errors and to the constraint forces. RBDL's
/// virtual interface takes Model& and uses the Model's own state; Sinew adds
/// the same operations on a (const Model&, Data&) pair (the *Data methods) so
/// that constraint sets can be evaluated from several threads. The built-in
/// constraints implement both; a user's constraint that implements only
/// RBDL's interface works with the RBDL-style functions.
///
/// The `time` argument (s) of every method is passed through for user
/// constraints; the built-in constraints do not depend on it.
#ifndef RBDL_CONSTRAINT_H
#define RBDL_CONSTRAINT_H

#include <limits>
#include <string>
#include <vector>

#include "rbdl/rbdl_math.h"
#include "rbdl/rbdl_mathutils.h"
#include "rbdl/Model.h"

namespace RigidBodyDynamics {

/// Kind of a constraint (group).
enum ConstraintType {
  ConstraintTypeContact = 0,
  ConstraintTypeLoop,
  ConstraintTypeCustom,
  ConstraintTypeLast,
};

/// Scratch memory of the constraint calculations (sized by ConstraintSet::Bind).
struct ConstraintCache {
  /// @{
  /// Scratch vectors and matrices (N = qdot_size); vecNZeros stays zero. The
  /// built-in constraints use them inside one call; user constraints may too.
  Math::VectorNd vecNZeros;
  Math::VectorNd vecNA, vecNB, vecNC, vecND;
  Math::Vector3d vec3A, vec3B, vec3C, vec3D, vec3E, vec3F;
  Math::Matrix3d mat3A, mat3B, mat3C, mat3D, mat3E, mat3F;
  Math::MatrixNd mat3NA, mat3NB, mat3NC, mat3ND;
  Math::MatrixNd mat6NA, mat6NB, mat6NC, mat6ND;
  Math::SpatialVector svecA, svecB, svecC, svecD, svecE, svecF;
  Math::SpatialTransform stA, stB, stC, stD;
  /// @}
  /// Empty scratch memory (sized by ConstraintSet::Bind).
  ConstraintCache() {}
};

/// Sinew: derivatives of the constraint terms of the constrained dynamics
/// H qdd + C = tau + G^T lambda, G qdd = gamma, with lambda and qdd held fixed
/// (base coordinates; per unit of q and qdot; n = qdot_size, m = rows of the
/// set). gamma is without Baumgarte terms. Filled by CalcConstraintsDerivatives.
struct ConstraintDerivatives {
  Math::MatrixNd dGTlambda_dq;  ///< n x n: d(G(q)^T lambda)/dq
  Math::MatrixNd dacc_dq;       ///< m x n: d(G(q) qdd - gamma(q, qdot))/dq
  Math::MatrixNd dacc_dqdot;    ///< m x n: d(G(q) qdd - gamma(q, qdot))/dqdot
  Math::MatrixNd dvel_dq;       ///< m x n: d(G(q) qdot)/dq
  /// m x n: d(position error)/dq (CalcConstraintsPositionError; zero rows for
  /// rows without a position-level error).
  Math::MatrixNd derr_dq;
};

/// Base class of all constraints (a group of rows of the constraint set);
/// user constraints derive from it and implement the pure virtual methods.
class RBDL_DLLAPI Constraint {
 public:
  virtual ~Constraint() {}
  /// A nameless custom constraint without rows.
  Constraint()
      : Constraint(NULL, ConstraintTypeCustom, 0, std::numeric_limits<unsigned int>::max()) {}
  /// @param nameOfConstraint name for look-ups and messages (may be NULL)
  /// @param typeOfConstraint a ConstraintType
  /// @param sizeOfConstraint number of rows
  /// @param userDefinedIdNumber user id (std::numeric_limits<unsigned int>::max() for none)
  Constraint(const char* nameOfConstraint, unsigned int typeOfConstraint,
             unsigned int sizeOfConstraint, unsigned int userDefinedIdNumber)
      : name(nameOfConstraint ? nameOfConstraint : ""),
        id(userDefinedIdNumber),
        typeOfConstraint(typeOfConstraint),
        sizeOfConstraint(sizeOfConstraint),
        rowInSystem(0),
        baumgarteParameters(1. / 0.1, 1. / 0.1),
        baumgarteEnabled(false),
        positionConstraint(sizeOfConstraint, false),
        velocityConstraint(sizeOfConstraint, false) {}

  // ------------------------------------------------- RBDL's virtual interface

  /// Sizes the constraint's own memory for the model.
  virtual void bind(const Model& model) = 0;
  /// Writes this constraint's rows of the system Jacobian G (all columns).
  virtual void calcConstraintJacobian(Model& model, const double time, const Math::VectorNd& Q,
                                      const Math::VectorNd& QDot, Math::MatrixNd& GSysOutput,
                                      ConstraintCache& cache, bool updateKinematics = false) = 0;
  /// Writes this constraint's rows of gamma, where G qdd = gamma.
  virtual void calcGamma(Model& model, const double time, const Math::VectorNd& Q,
                         const Math::VectorNd& QDot, const Math::MatrixNd& GSys,
                         Math::VectorNd& gammaSysOutput, ConstraintCache& cache,
                         bool updateKinematics = false) = 0;
  /// Writes the position errors (0 for rows without a position-level error).
  virtual void calcPositionError(Model& model, const double time, const Math::VectorNd& Q,
                                 Math::VectorNd& errSysOutput, ConstraintCache& cache,
                                 bool updateKinematics = false) = 0;
  /// Writes the velocity errors (0 for rows without a velocity-level error).
  virtual void calcVelocityError(Model& model, const double time, const Math::VectorNd& Q,
                                 const Math::VectorNd& QDot, const Math::MatrixNd& GSys,
                                 Math::VectorNd& derrSysOutput, ConstraintCache& cache,
                                 bool updateKinematics = false) = 0;
  /// Resolves the multipliers of this constraint into spatial forces on the
  /// bodies involved, at the constraint frames returned in
  /// constraintBodyFramesOutput and in their coordinates (or at the frame
  /// origins in base orientation, with body ids 0, when resolveAllInRootFrame).
  virtual void calcConstraintForces(Model& model, const double time, const Math::VectorNd& Q,
                                    const Math::VectorNd& QDot, const Math::MatrixNd& GSys,
                                    const Math::VectorNd& LagrangeMultipliersSys,
                                    std::vector<unsigned int>& constraintBodiesOutput,
                                    std::vector<Math::SpatialTransform>& constraintBodyFramesOutput,
                                    std::vector<Math::SpatialVector>& constraintForcesOutput,
                                    ConstraintCache& cache, bool resolveAllInRootFrame = false,
                                    bool updateKinematics = false) = 0;

  // ------------------------------- Sinew: the same on a (const Model&, Data&)
  // Defaults forward to RBDL's interface when data is the Model's own state
  // and throw RBDLMissingImplementationError otherwise.

  /// calcConstraintJacobian on a (const Model&, Data&) pair (thread-safe form).
  virtual void calcConstraintJacobianData(const Model& model, Data& data, const double time,
                                          const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                          Math::MatrixNd& GSysOutput, ConstraintCache& cache,
                                          bool updateKinematics);
  /// calcGamma on a (const Model&, Data&) pair.
  virtual void calcGammaData(const Model& model, Data& data, const double time,
                             const Math::VectorNd& Q, const Math::VectorNd& QDot,
                             const Math::MatrixNd& GSys, Math::VectorNd& gammaSysOutput,
                             ConstraintCache& cache, bool updateKinematics);
  /// calcPositionError on a (const Model&, Data&) pair.
  virtual void calcPositionErrorData(const Model& model, Data& data, const double time,
                                     const Math::VectorNd& Q, Math::VectorNd& errSysOutput,
                                     ConstraintCache& cache, bool updateKinematics);
  /// calcVelocityError on a (const Model&, Data&) pair.
  virtual void calcVelocityErrorData(const Model& model, Data& data, const double time,
                                     const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                     const Math::MatrixNd& GSys, Math::VectorNd& derrSysOutput,
                                     ConstraintCache& cache, bool updateKinematics);
  /// calcConstraintForces on a (const Model&, Data&) pair.
  virtual void calcConstraintForcesData(
      const Model& model, Data& data, const double time, const Math::VectorNd& Q,
      const Math::VectorNd& QDot, const Math::MatrixNd& GSys,
      const Math::VectorNd& LagrangeMultipliersSys,
      std::vector<unsigned int>& constraintBodiesOutput,
      std::vector<Math::SpatialTransform>& constraintBodyFramesOutput,
      std::vector<Math::SpatialVector>& constraintForcesOutput, ConstraintCache& cache,
      bool resolveAllInRootFrame, bool updateKinematics);

  /// Sinew: adds this constraint's part of `out` (sized and zeroed by
  /// CalcConstraintsDerivatives): its rows of dacc_dq, dacc_dqdot, dvel_dq and derr_dq,
  /// and its term of dGTlambda_dq with its entries of LagrangeMultipliersSys.
  /// `data` holds the kinematics of Q, QDot and QDDot. The built-in contact and
  /// loop constraints implement it; the default throws
  /// RBDLMissingImplementationError naming the constraint.
  virtual void calcDerivativesData(const Model& model, Data& data, const double time,
                                   const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                   const Math::VectorNd& QDDot,
                                   const Math::VectorNd& LagrangeMultipliersSys,
                                   ConstraintDerivatives& out, ConstraintCache& cache);

  // ------------------------------------------------------------ helpers

  /// Places the constraint's first row at rowIndex of the system (called by ConstraintSet).
  void addToConstraintSet(const unsigned int rowIndex) { rowInSystem = rowIndex; }
  /// The user id (std::numeric_limits<unsigned int>::max() when none was given).
  unsigned int getUserDefinedId() { return id; }
  /// Sets the user id.
  void setUserDefinedId(unsigned int userDefinedId) { id = userDefinedId; }
  /// This constraint's rows of the system Jacobian GSys.
  void getConstraintJacobian(const Math::MatrixNd& GSys, Math::MatrixNd& GConstraint) {
    GConstraint = GSys.block(rowInSystem, 0, sizeOfConstraint, GSys.cols());
  }
  /// This constraint's entries of the system gamma.
  void getGamma(const Math::VectorNd& gammaSys, Math::VectorNd& gammaConstraint) {
    gammaConstraint = gammaSys.segment(rowInSystem, sizeOfConstraint);
  }
  /// This constraint's entries of the system position error.
  void getPositionError(const Math::VectorNd& errSys, Math::VectorNd& errConstraint) {
    errConstraint = errSys.segment(rowInSystem, sizeOfConstraint);
  }
  /// This constraint's entries of the system velocity error.
  void getVelocityError(const Math::VectorNd& derrSys, Math::VectorNd& derrConstraint) {
    derrConstraint = derrSys.segment(rowInSystem, sizeOfConstraint);
  }
  /// [0]: velocity-error coefficient alpha, [1]: position-error coefficient beta.
  void getBaumgarteStabilizationParameters(Math::Vector2d& bgParamsUpd) {
    bgParamsUpd = baumgarteParameters;
  }
  /// -2 alpha errVel - beta^2 errPos for this constraint's own error vectors.
  void getBaumgarteStabilizationForces(const Math::VectorNd& errPos, const Math::VectorNd& errVel,
                                       Math::VectorNd& baumgarteForces) {
    baumgarteForces = -2. * baumgarteParameters[0] * errVel -
                      baumgarteParameters[1] * baumgarteParameters[1] * errPos;
  }
  /// Adds the Baumgarte terms of this constraint's rows to the system gamma.
  void addInBaumgarteStabilizationForces(const Math::VectorNd& errPosSys,
                                         const Math::VectorNd& errVelSys,
                                         Math::VectorNd& gammaSysOutput) {
    for (unsigned int i = 0; i < sizeOfConstraint; ++i)
      gammaSysOutput[rowInSystem + i] +=
          -2. * baumgarteParameters[0] * errVelSys[rowInSystem + i] -
          baumgarteParameters[1] * baumgarteParameters[1] * errPosSys[rowInSystem + i];
  }
  /// The ConstraintType.
  unsigned int getConstraintType() { return typeOfConstraint; }
  /// Number of rows.
  unsigned int getConstraintSize() { return sizeOfConstraint; }
  /// First row of this constraint in G.
  unsigned int getConstraintIndex() { return rowInSystem; }
  /// alpha = beta = 1 / tStab (s); throws for tStab <= 0.
  void setBaumgarteTimeConstant(double tStab);
  /// Switches the Baumgarte terms of this constraint on or off.
  void setEnableBaumgarteStabilization(bool flagEnableBaumgarteStabilization) {
    baumgarteEnabled = flagEnableBaumgarteStabilization;
  }
  /// True when the Baumgarte terms are added to gamma.
  bool isBaumgarteStabilizationEnabled() { return baumgarteEnabled; }
  /// Row constraintSubIndex reports position and velocity errors (Baumgarte
  /// then corrects both); throws RBDLInvalidParameterError for a bad index.
  void enableConstraintErrorFromPositionLevel(unsigned int constraintSubIndex);
  /// Row constraintSubIndex reports a velocity error only.
  void enableConstraintErrorFromVelocityLevel(unsigned int constraintSubIndex);
  /// Row constraintSubIndex reports neither error (acceleration level only).
  void enableConstraintErrorFromAccelerationLevel(unsigned int constraintSubIndex);
  /// Every row reports position and velocity errors.
  void enableConstraintErrorFromPositionLevel();
  /// Every row reports a velocity error only.
  void enableConstraintErrorFromVelocityLevel();
  /// No row reports an error.
  void enableConstraintErrorFromAccelerationLevel();
  /// True if row constraintSubIndex reports a position error.
  bool getPositionLevelError(unsigned int constraintSubIndex);
  /// True if row constraintSubIndex reports a velocity error.
  bool getVelocityLevelError(unsigned int constraintSubIndex);
  /// The name ("" when none was given).
  const char* getName() { return name.c_str(); }
  /// The bodies the constraint acts on (contacts: body, 0; loops: predecessor, successor).
  const std::vector<unsigned int>& getBodyIds() { return bodyIds; }
  /// The constraint frames on those bodies (body coordinates).
  const std::vector<Math::SpatialTransform>& getBodyFrames() { return bodyFrames; }

 protected:
  /// Name for error messages: "constraint 'name'" or "constraint at row r".
  std::string describe() const;
  /// Throws RBDLInvalidParameterError (naming function) unless
  /// constraintSubIndex < sizeOfConstraint.
  void checkSubIndex(unsigned int constraintSubIndex, const char* function) const;

  std::string name;                                ///< Name ("" for none).
  unsigned int id;                                 ///< User id.
  unsigned int typeOfConstraint;                   ///< A ConstraintType.
  unsigned int sizeOfConstraint;                   ///< Number of rows.
  unsigned int rowInSystem;                        ///< First row in the system.
  std::vector<unsigned int> bodyIds;               ///< Bodies involved.
  std::vector<Math::SpatialTransform> bodyFrames;  ///< Constraint frames on those bodies.
  /// Baumgarte coefficients [alpha, beta] (1/s), default 1 / 0.1 s.
  Math::Vector2d baumgarteParameters;
  bool baumgarteEnabled;                 ///< Baumgarte terms on or off.
  std::vector<bool> positionConstraint;  ///< Per row: reports a position error.
  std::vector<bool> velocityConstraint;  ///< Per row: reports a velocity error.
};

/// Base of the built-in constraints: they implement the (const Model&,
/// Data&) forms, and RBDL's Model& interface evaluates those on the Model's
/// own state.
class RBDL_DLLAPI DataConstraint : public Constraint {
 public:
  using Constraint::Constraint;

  /// Evaluates calcConstraintJacobianData on the Model's own state.
  void calcConstraintJacobian(Model& model, const double time, const Math::VectorNd& Q,
                              const Math::VectorNd& QDot, Math::MatrixNd& GSysOutput,
                              ConstraintCache& cache, bool updateKinematics = false) override {
    calcConstraintJacobianData(model, model.internalData(), time, Q, QDot, GSysOutput, cache,
                               updateKinematics);
  }
  /// Evaluates calcGammaData on the Model's own state.
  void calcGamma(Model& model, const double time, const Math::VectorNd& Q,
                 const Math::VectorNd& QDot, const Math::MatrixNd& GSys,
                 Math::VectorNd& gammaSysOutput, ConstraintCache& cache,
                 bool updateKinematics = false) override {
    calcGammaData(model, model.internalData(), time, Q, QDot, GSys, gammaSysOutput, cache,
                  updateKinematics);
  }
  /// Evaluates calcPositionErrorData on the Model's own state.
  void calcPositionError(Model& model, const double time, const Math::VectorNd& Q,
                         Math::VectorNd& errSysOutput, ConstraintCache& cache,
                         bool updateKinematics = false) override {
    calcPositionErrorData(model, model.internalData(), time, Q, errSysOutput, cache,
                          updateKinematics);
  }
  /// Evaluates calcVelocityErrorData on the Model's own state.
  void calcVelocityError(Model& model, const double time, const Math::VectorNd& Q,
                         const Math::VectorNd& QDot, const Math::MatrixNd& GSys,
                         Math::VectorNd& derrSysOutput, ConstraintCache& cache,
                         bool updateKinematics = false) override {
    calcVelocityErrorData(model, model.internalData(), time, Q, QDot, GSys, derrSysOutput, cache,
                          updateKinematics);
  }
  /// Evaluates calcConstraintForcesData on the Model's own state.
  void calcConstraintForces(Model& model, const double time, const Math::VectorNd& Q,
                            const Math::VectorNd& QDot, const Math::MatrixNd& GSys,
                            const Math::VectorNd& LagrangeMultipliersSys,
                            std::vector<unsigned int>& constraintBodiesOutput,
                            std::vector<Math::SpatialTransform>& constraintBodyFramesOutput,
                            std::vector<Math::SpatialVector>& constraintForcesOutput,
                            ConstraintCache& cache, bool resolveAllInRootFrame = false,
                            bool updateKinematics = false) override {
    calcConstraintForcesData(model, model.internalData(), time, Q, QDot, GSys,
                             LagrangeMultipliersSys, constraintBodiesOutput,
                             constraintBodyFramesOutput, constraintForcesOutput, cache,
                             resolveAllInRootFrame, updateKinematics);
  }
};

}  // namespace RigidBodyDynamics

#endif
