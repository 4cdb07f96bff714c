// Sinew: the constraint base class.
#include "rbdl/Constraint.h"

#include <sstream>

#include "rbdl/rbdl_errors.h"

namespace RigidBodyDynamics {

using namespace Math;

namespace {
bool isOwnData(const Model& model, const Data& data) {
  return static_cast<const Data*>(&model) == &data;
}
}  // namespace

std::string Constraint::describe() const {
  std::ostringstream out;
  if (!name.empty())
    out << "constraint '" << name << "'";
  else
    out << "constraint at row " << rowInSystem;
  if (id != std::numeric_limits<unsigned int>::max()) out << " (user id " << id << ")";
  return out.str();
}

void Constraint::checkSubIndex(unsigned int constraintSubIndex, const char* function) const {
  if (constraintSubIndex < sizeOfConstraint) return;
  std::ostringstream msg;
  msg << function << ": " << describe() << " has " << sizeOfConstraint << " rows, got sub-index "
      << constraintSubIndex;
  throw Errors::RBDLInvalidParameterError(msg.str());
}

// The default Data forms: RBDL's interface works on the Model's own state only.
#define SINEW_FORWARD_OR_THROW(call)                                                      \
  if (!isOwnData(model, data))                                                            \
    throw Errors::RBDLMissingImplementationError(                                         \
        describe() +                                                                      \
        " implements only RBDL's Model& interface; it cannot be evaluated on a separate " \
        "Data (use the RBDL-style functions or implement the *Data methods)");            \
  call

void Constraint::calcConstraintJacobianData(const Model& model, Data& data, const double time,
                                            const VectorNd& Q, const VectorNd& QDot,
                                            MatrixNd& GSysOutput, ConstraintCache& cache,
                                            bool updateKinematics) {
  SINEW_FORWARD_OR_THROW(calcConstraintJacobian(const_cast<Model&>(model), time, Q, QDot,
                                                GSysOutput, cache, updateKinematics));
}

void Constraint::calcGammaData(const Model& model, Data& data, const double time, const VectorNd& Q,
                               const VectorNd& QDot, const MatrixNd& GSys, VectorNd& gammaSysOutput,
                               ConstraintCache& cache, bool updateKinematics) {
  SINEW_FORWARD_OR_THROW(calcGamma(const_cast<Model&>(model), time, Q, QDot, GSys, gammaSysOutput,
                                   cache, updateKinematics));
}

void Constraint::calcPositionErrorData(const Model& model, Data& data, const double time,
                                       const VectorNd& Q, VectorNd& errSysOutput,
                                       ConstraintCache& cache, bool updateKinematics) {
  SINEW_FORWARD_OR_THROW(
      calcPositionError(const_cast<Model&>(model), time, Q, errSysOutput, cache, updateKinematics));
}

void Constraint::calcVelocityErrorData(const Model& model, Data& data, const double time,
                                       const VectorNd& Q, const VectorNd& QDot,
                                       const MatrixNd& GSys, VectorNd& derrSysOutput,
                                       ConstraintCache& cache, bool updateKinematics) {
  SINEW_FORWARD_OR_THROW(calcVelocityError(const_cast<Model&>(model), time, Q, QDot, GSys,
                                           derrSysOutput, cache, updateKinematics));
}

void Constraint::calcConstraintForcesData(const Model& model, Data& data, const double time,
                                          const VectorNd& Q, const VectorNd& QDot,
                                          const MatrixNd& GSys,
                                          const VectorNd& LagrangeMultipliersSys,
                                          std::vector<unsigned int>& constraintBodiesOutput,
                                          std::vector<SpatialTransform>& constraintBodyFramesOutput,
                                          std::vector<SpatialVector>& constraintForcesOutput,
                                          ConstraintCache& cache, bool resolveAllInRootFrame,
                                          bool updateKinematics) {
  SINEW_FORWARD_OR_THROW(calcConstraintForces(const_cast<Model&>(model), time, Q, QDot, GSys,
                                              LagrangeMultipliersSys, constraintBodiesOutput,
                                              constraintBodyFramesOutput, constraintForcesOutput,
                                              cache, resolveAllInRootFrame, updateKinematics));
}
#undef SINEW_FORWARD_OR_THROW

void Constraint::calcDerivativesData(const Model&, Data&, const double, const VectorNd&,
                                     const VectorNd&, const VectorNd&, const VectorNd&,
                                     ConstraintDerivatives&, ConstraintCache&) {
  throw Errors::RBDLMissingImplementationError(
      describe() +
      " does not implement calcDerivativesData: its derivatives are unknown (implement it in "
      "the constraint's class)");
}

void Constraint::setBaumgarteTimeConstant(double tStab) {
  if (!(tStab > 0.) || !std::isfinite(tStab)) {
    std::ostringstream msg;
    msg << "setBaumgarteTimeConstant: " << describe()
        << ": the time constant must be positive and finite, got " << tStab << " s";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  baumgarteParameters = Vector2d(1. / tStab, 1. / tStab);
}

void Constraint::enableConstraintErrorFromPositionLevel(unsigned int i) {
  checkSubIndex(i, "enableConstraintErrorFromPositionLevel");
  positionConstraint[i] = true;
  velocityConstraint[i] = true;
}
void Constraint::enableConstraintErrorFromVelocityLevel(unsigned int i) {
  checkSubIndex(i, "enableConstraintErrorFromVelocityLevel");
  positionConstraint[i] = false;
  velocityConstraint[i] = true;
}
void Constraint::enableConstraintErrorFromAccelerationLevel(unsigned int i) {
  checkSubIndex(i, "enableConstraintErrorFromAccelerationLevel");
  positionConstraint[i] = false;
  velocityConstraint[i] = false;
}
void Constraint::enableConstraintErrorFromPositionLevel() {
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    enableConstraintErrorFromPositionLevel(i);
}
void Constraint::enableConstraintErrorFromVelocityLevel() {
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    enableConstraintErrorFromVelocityLevel(i);
}
void Constraint::enableConstraintErrorFromAccelerationLevel() {
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    enableConstraintErrorFromAccelerationLevel(i);
}
bool Constraint::getPositionLevelError(unsigned int i) {
  checkSubIndex(i, "getPositionLevelError");
  return positionConstraint[i];
}
bool Constraint::getVelocityLevelError(unsigned int i) {
  checkSubIndex(i, "getVelocityLevelError");
  return velocityConstraint[i];
}

}  // namespace RigidBodyDynamics
