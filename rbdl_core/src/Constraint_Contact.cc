// Sinew: contact constraints.
#include "rbdl/Constraint_Contact.h"

#include <sstream>

#include "rbdl/Derivatives.h"
#include "rbdl/rbdl_errors.h"
#include "rbdl/tpl/Common.h"

namespace RigidBodyDynamics {

using namespace Math;

namespace {
void checkUnitNormal(const Vector3d& normal, const std::string& what) {
  if (!normal.allFinite() || std::fabs(normal.norm() - 1.) > 1e-10) {
    std::ostringstream msg;
    msg << what << ": the contact normal (" << normal.transpose()
        << ") must be a unit vector, its norm is " << normal.norm();
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
}
}  // namespace

ContactConstraint::ContactConstraint()
    : DataConstraint("", ConstraintTypeContact, 1, std::numeric_limits<unsigned int>::max()),
      groundPoint(Vector3d::Zero()) {}

ContactConstraint::ContactConstraint(const unsigned int bodyId, const Vector3d& bodyPoint,
                                     const Vector3d& groundConstraintNormalVectors,
                                     const char* contactConstraintName, unsigned int userDefinedId,
                                     bool enableBaumgarteStabilization,
                                     double stabilizationTimeConstant, bool velocityLevelConstraint)
    : DataConstraint(contactConstraintName, ConstraintTypeContact, 1, userDefinedId),
      groundPoint(Vector3d::Zero()) {
  checkUnitNormal(groundConstraintNormalVectors, "ContactConstraint " + describe());
  if (!bodyPoint.allFinite())
    throw Errors::RBDLInvalidParameterError("ContactConstraint " + describe() +
                                            ": the body point is not finite");
  T.push_back(groundConstraintNormalVectors);
  bodyIds = {bodyId, 0};
  bodyFrames = {SpatialTransform(Matrix3d::Identity(), bodyPoint),
                SpatialTransform(Matrix3d::Identity(), groundPoint)};
  setEnableBaumgarteStabilization(enableBaumgarteStabilization);
  setBaumgarteTimeConstant(stabilizationTimeConstant);
  // A contact has no position-level error (the ground point is not stored).
  positionConstraint[0] = false;
  velocityConstraint[0] = velocityLevelConstraint;
}

void ContactConstraint::appendNormalVector(const Vector3d& normal, bool velocityLevelConstraint) {
  checkUnitNormal(normal, "ContactConstraint::appendNormalVector " + describe());
  for (const Vector3d& existing : T)
    if (std::fabs(existing.dot(normal)) > 1e-10) {
      std::ostringstream msg;
      msg << "ContactConstraint::appendNormalVector " << describe() << ": normal ("
          << normal.transpose() << ") is not orthogonal to normal (" << existing.transpose()
          << ") of the same point: the constraint Jacobian would be singular";
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
  if (T.size() == 3)
    throw Errors::RBDLInvalidParameterError("ContactConstraint::appendNormalVector " + describe() +
                                            ": a point contact has at most 3 normals");
  T.push_back(normal);
  positionConstraint.push_back(false);
  velocityConstraint.push_back(velocityLevelConstraint);
  ++sizeOfConstraint;
}

void ContactConstraint::bind(const Model& model) {
  if (!model.IsBodyId(bodyIds[0])) {
    std::ostringstream msg;
    msg << "ConstraintSet::Bind: " << describe() << " is on body id " << bodyIds[0]
        << ", which is not a body of the model";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
}

void ContactConstraint::calcConstraintJacobianData(const Model& model, Data& data, const double,
                                                   const VectorNd& Q, const VectorNd&,
                                                   MatrixNd& GSysOutput, ConstraintCache& cache,
                                                   bool updateKinematics) {
  Internal::checkData("ContactConstraint::calcConstraintJacobianData", model, data);
  // One point Jacobian serves every normal of the point: row i = n_i^T J_p.
  cache.mat3NA.setZero();
  CalcPointJacobian<double>(model, data, Q, bodyIds[0], bodyFrames[0].r, cache.mat3NA,
                            updateKinematics);
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    GSysOutput.row(rowInSystem + i).noalias() = T[i].transpose() * cache.mat3NA;
}

void ContactConstraint::calcGammaData(const Model& model, Data& data, const double,
                                      const VectorNd& Q, const VectorNd& QDot, const MatrixNd&,
                                      VectorNd& gammaSysOutput, ConstraintCache& cache,
                                      bool updateKinematics) {
  Internal::checkData("ContactConstraint::calcGammaData", model, data);
  // gamma = -n . (point acceleration at qdd = 0).
  const Vector3d a0 = CalcPointAcceleration<double>(model, data, Q, QDot, cache.vecNZeros,
                                                    bodyIds[0], bodyFrames[0].r, updateKinematics);
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    gammaSysOutput[rowInSystem + i] = -T[i].dot(a0);
}

// Row i reads G_i qdd - gamma_i = n_i . a_p(q, qdot, qdd), G_i qdot = n_i . v_p and
// err_i = n_i . (p - p_0); the force sum_i lambda_i n_i is fixed in base coordinates.
void ContactConstraint::calcDerivativesData(const Model& model, Data& data, const double,
                                            const VectorNd& Q, const VectorNd& QDot,
                                            const VectorNd& QDDot, const VectorNd& lambda,
                                            ConstraintDerivatives& out, ConstraintCache& cache) {
  Internal::checkData("ContactConstraint::calcDerivativesData", model, data);
  CalcPointAcceleration6DDerivatives(model, data, Q, QDot, QDDot, bodyIds[0], bodyFrames[0].r,
                                     cache.mat6NA, cache.mat6NB, cache.mat6NC, false);
  cache.mat3NA.setZero();
  CalcPointJacobian<double>(model, data, Q, bodyIds[0], bodyFrames[0].r, cache.mat3NA, false);
  Vector3d force = Vector3d::Zero();
  for (unsigned int i = 0; i < sizeOfConstraint; ++i) {
    const unsigned int row = rowInSystem + i;
    if (positionConstraint[i]) out.derr_dq.row(row).noalias() = T[i].transpose() * cache.mat3NA;
    out.dvel_dq.row(row).noalias() = T[i].transpose() * cache.mat6NA.bottomRows<3>();
    out.dacc_dq.row(row).noalias() = T[i].transpose() * cache.mat6NB.bottomRows<3>();
    out.dacc_dqdot.row(row).noalias() = T[i].transpose() * cache.mat6NC.bottomRows<3>();
    force += lambda[row] * T[i];
  }
  SpatialVector wrench;
  wrench << Vector3d::Zero(), force;
  MatrixNd dtau_dq;
  CalcPointJacobian6DTransposeDerivative(model, data, Q, bodyIds[0], bodyFrames[0].r, wrench,
                                         nullptr, dtau_dq, false);
  out.dGTlambda_dq += dtau_dq;
}

void ContactConstraint::calcPositionErrorData(const Model& model, Data& data, const double,
                                              const VectorNd& Q, VectorNd& errSysOutput,
                                              ConstraintCache&, bool updateKinematics) {
  Internal::checkData("ContactConstraint::calcPositionErrorData", model, data);
  const Vector3d p = CalcBodyToBaseCoordinates<double>(model, data, Q, bodyIds[0], bodyFrames[0].r,
                                                       updateKinematics);
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    errSysOutput[rowInSystem + i] = positionConstraint[i] ? T[i].dot(p - groundPoint) : 0.;
}

void ContactConstraint::calcVelocityErrorData(const Model& model, Data& data, const double,
                                              const VectorNd& Q, const VectorNd& QDot,
                                              const MatrixNd&, VectorNd& derrSysOutput,
                                              ConstraintCache&, bool updateKinematics) {
  Internal::checkData("ContactConstraint::calcVelocityErrorData", model, data);
  const Vector3d v = CalcPointVelocity<double>(model, data, Q, QDot, bodyIds[0], bodyFrames[0].r,
                                               updateKinematics);
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    derrSysOutput[rowInSystem + i] = velocityConstraint[i] ? T[i].dot(v) : 0.;
}

void ContactConstraint::calcConstraintForcesData(
    const Model& model, Data& data, const double, const VectorNd& Q, const VectorNd&,
    const MatrixNd&, const VectorNd& LagrangeMultipliersSys,
    std::vector<unsigned int>& constraintBodiesOutput,
    std::vector<SpatialTransform>& constraintBodyFramesOutput,
    std::vector<SpatialVector>& constraintForcesOutput, ConstraintCache&,
    bool resolveAllInRootFrame, bool updateKinematics) {
  Internal::checkData("ContactConstraint::calcConstraintForcesData", model, data);
  Vector3d f = Vector3d::Zero();
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    f += T[i] * LagrangeMultipliersSys[rowInSystem + i];
  constraintBodiesOutput.resize(2);
  constraintBodyFramesOutput.resize(2);
  constraintForcesOutput.resize(2);
  // As RBDL 3.3.1: the ground's share is the pure force -f in the ground frame (base
  // orientation, at the ground point, the base origin); RBDL programs read it there.
  const Vector3d p = CalcBodyToBaseCoordinates<double>(model, data, Q, bodyIds[0], bodyFrames[0].r,
                                                       updateKinematics);
  constraintBodyFramesOutput[1] = SpatialTransform(Matrix3d::Identity(), groundPoint);
  if (resolveAllInRootFrame) {
    constraintBodiesOutput = {0, 0};
    constraintBodyFramesOutput[0] = SpatialTransform(Matrix3d::Identity(), p);
    constraintForcesOutput[0] = SpatialVector(0., 0., 0., f[0], f[1], f[2]);
  } else {
    const Matrix3d E = CalcBodyWorldOrientation<double>(model, data, Q, bodyIds[0], false);
    constraintBodiesOutput = bodyIds;
    constraintBodyFramesOutput[0] = bodyFrames[0];
    const Vector3d f_body = E * f;
    constraintForcesOutput[0] = SpatialVector(0., 0., 0., f_body[0], f_body[1], f_body[2]);
  }
  constraintForcesOutput[1] = SpatialVector(0., 0., 0., -f[0], -f[1], -f[2]);
}

void ContactConstraint::calcPointAccelerations(Model& model, const VectorNd& Q,
                                               const VectorNd& QDot, const VectorNd& QDDot,
                                               std::vector<Vector3d>& pointAccelerationSysUpd,
                                               bool updateKinematics) {
  Vector3d a;
  calcPointAccelerations(model, Q, QDot, QDDot, a, updateKinematics);
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    pointAccelerationSysUpd[rowInSystem + i] = a;
}

void ContactConstraint::calcPointAccelerations(Model& model, const VectorNd& Q,
                                               const VectorNd& QDot, const VectorNd& QDDot,
                                               Vector3d& pointAccelerationUpd,
                                               bool updateKinematics) {
  pointAccelerationUpd =
      CalcPointAcceleration(model, Q, QDot, QDDot, bodyIds[0], bodyFrames[0].r, updateKinematics);
}

void ContactConstraint::calcPointAccelerationError(
    const std::vector<Vector3d>& pointAccelerationsSys, VectorNd& ddErrSysUpd) {
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    ddErrSysUpd[rowInSystem + i] = T[i].dot(pointAccelerationsSys[rowInSystem + i]);
}

void ContactConstraint::calcPointForceJacobian(Model& model, const VectorNd& Q, ConstraintCache&,
                                               std::vector<SpatialVector>& fExtSysUpd,
                                               bool updateKinematics) {
  const Vector3d p =
      CalcBodyToBaseCoordinates(model, Q, bodyIds[0], bodyFrames[0].r, updateKinematics);
  for (unsigned int i = 0; i < sizeOfConstraint; ++i) {
    const Vector3d f = -T[i];
    const Vector3d n = p.cross(f);
    fExtSysUpd[rowInSystem + i] = SpatialVector(n[0], n[1], n[2], f[0], f[1], f[2]);
  }
}

}  // namespace RigidBodyDynamics
