// Sinew: loop constraints (Featherstone chapter 8). Each row constrains the
// relative spatial velocity of frame S (successor) with respect to frame P
// (predecessor) along one axis fixed in P; velocities are taken at the two
// frame origins, in base orientation. The axes are carried into base
// coordinates as RBDL 3.3.1 carries them by default (see axisInBase), so that G, gamma, the
// velocity errors and the multipliers are RBDL's.
#include "rbdl/Constraint_Loop.h"

#include <sstream>

#include "rbdl/Derivatives.h"
#include "rbdl/rbdl_errors.h"
#include "rbdl/tpl/Common.h"

namespace RigidBodyDynamics {

using namespace Math;

namespace {

void checkUnitAxis(const SpatialVector& axis, const std::string& what) {
  if (!axis.allFinite() || std::fabs(axis.norm() - 1.) > 1e-10) {
    std::ostringstream msg;
    msg << what << ": the constraint axis (" << axis.transpose()
        << ") must be a unit spatial vector, its norm is " << axis.norm();
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
}

/// [w x a_w; w x a_v]: how a 6D axis in base orientation turns with angular velocity w.
SpatialVector turned(const Vector3d& w, const SpatialVector& a) {
  SpatialVector out;
  out << w.cross(Vector3d(a.head<3>())), w.cross(Vector3d(a.tail<3>()));
  return out;
}

}  // namespace

// RBDL 3.3.1 applies the Pluecker transform (E_P, r_P) to T = [w; v]: [E w; E (v - r x w)].
// The r x w term mixes the origin of P into the linear part of rotational axes; RBDL
// programs rely on the resulting rows and multipliers, so it is the default.
SpatialVector LoopConstraint::axisInBase(const SpatialTransform& P,
                                         const SpatialVector& axis) const {
  const Vector3d w = axis.head<3>();
  SpatialVector a;
  a.head<3>() = P.E * w;
  a.tail<3>() = P.E * Vector3d(axis.tail<3>());
  if (axisConvention == LoopAxisConvention::RBDL) a.tail<3>() -= P.E * P.r.cross(w);
  return a;
}

// A change of q_j turns E by [w_j]x and moves r by v_j: turned(w_j, a), minus E (v_j x w)
// for RBDL's r x w term.
SpatialVector LoopConstraint::axisChange(const SpatialTransform& P, const SpatialVector& axis,
                                         const SpatialVector& a,
                                         const SpatialVector& jacobianColumn) const {
  SpatialVector da = turned(Vector3d(jacobianColumn.head<3>()), a);
  if (axisConvention == LoopAxisConvention::RBDL)
    da.tail<3>() -= P.E * Vector3d(jacobianColumn.tail<3>()).cross(Vector3d(axis.head<3>()));
  return da;
}

// RBDL's gamma uses the spatial cross product V_P x a (Featherstone eq. 8.30's form); the
// axes fixed in P turn with P's angular velocity only.
SpatialVector LoopConstraint::axisRate(const SpatialVector& V, const SpatialVector& a) const {
  if (axisConvention == LoopAxisConvention::RBDL) return crossm(V, a);
  return turned(Vector3d(V.head<3>()), a);
}

LoopConstraint::LoopConstraint()
    : DataConstraint("", ConstraintTypeLoop, 0, std::numeric_limits<unsigned int>::max()) {}

LoopConstraint::LoopConstraint(const unsigned int bodyIdPredecessor,
                               const unsigned int bodyIdSuccessor,
                               const SpatialTransform& XPredecessor,
                               const SpatialTransform& XSuccessor,
                               const SpatialVector& constraintAxisInPredessor,
                               bool enableBaumgarteStabilization, double stabilizationTimeConstant,
                               const char* loopConstraintName, unsigned int userDefinedId,
                               bool positionLevelConstraint, bool velocityLevelConstraint)
    : DataConstraint(loopConstraintName, ConstraintTypeLoop, 1, userDefinedId) {
  checkUnitAxis(constraintAxisInPredessor, "LoopConstraint " + describe());
  T.push_back(constraintAxisInPredessor);
  bodyIds = {bodyIdPredecessor, bodyIdSuccessor};
  bodyFrames = {XPredecessor, XSuccessor};
  positionConstraint[0] = positionLevelConstraint;
  velocityConstraint[0] = velocityLevelConstraint;
  setEnableBaumgarteStabilization(enableBaumgarteStabilization);
  setBaumgarteTimeConstant(stabilizationTimeConstant);
}

void LoopConstraint::appendConstraintAxis(const SpatialVector& constraintAxis,
                                          bool positionLevelConstraint,
                                          bool velocityLevelConstraint) {
  checkUnitAxis(constraintAxis, "LoopConstraint::appendConstraintAxis " + describe());
  for (const SpatialVector& existing : T)
    if (std::fabs(existing.dot(constraintAxis)) > 1e-10) {
      std::ostringstream msg;
      msg << "LoopConstraint::appendConstraintAxis " << describe() << ": axis ("
          << constraintAxis.transpose() << ") is not orthogonal to axis (" << existing.transpose()
          << ")";
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
  if (T.size() == 6)
    throw Errors::RBDLInvalidParameterError("LoopConstraint::appendConstraintAxis " + describe() +
                                            ": at most 6 axes");
  T.push_back(constraintAxis);
  positionConstraint.push_back(positionLevelConstraint);
  velocityConstraint.push_back(velocityLevelConstraint);
  ++sizeOfConstraint;
}

void LoopConstraint::bind(const Model& model) {
  for (unsigned int k = 0; k < 2; ++k)
    if (bodyIds[k] != 0 && !model.IsBodyId(bodyIds[k])) {
      std::ostringstream msg;
      msg << "ConstraintSet::Bind: " << describe() << ": the " << (k ? "successor" : "predecessor")
          << " body id " << bodyIds[k] << " is not a body of the model";
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
  if (bodyIds[0] == bodyIds[1])
    throw Errors::RBDLInvalidParameterError("ConstraintSet::Bind: " + describe() +
                                            " connects a body to itself");
}

void LoopConstraint::framesInBase(const Model& model, Data& data, const VectorNd& Q,
                                  bool updateKinematics, SpatialTransform& P,
                                  SpatialTransform& S) const {
  if (updateKinematics) UpdateKinematicsCustom<double>(model, data, &Q, nullptr, nullptr);
  const Matrix3d Ep = CalcBodyWorldOrientation<double>(model, data, Q, bodyIds[0], false);
  const Matrix3d Es = CalcBodyWorldOrientation<double>(model, data, Q, bodyIds[1], false);
  P.E = Ep.transpose() * bodyFrames[0].E;
  P.r = CalcBodyToBaseCoordinates<double>(model, data, Q, bodyIds[0], bodyFrames[0].r, false);
  S.E = Es.transpose() * bodyFrames[1].E;
  S.r = CalcBodyToBaseCoordinates<double>(model, data, Q, bodyIds[1], bodyFrames[1].r, false);
}

void LoopConstraint::calcConstraintJacobianData(const Model& model, Data& data, const double,
                                                const VectorNd& Q, const VectorNd&,
                                                MatrixNd& GSysOutput, ConstraintCache& cache,
                                                bool updateKinematics) {
  Internal::checkData("LoopConstraint::calcConstraintJacobianData", model, data);
  framesInBase(model, data, Q, updateKinematics, cache.stA, cache.stB);
  cache.mat6NA.setZero();
  cache.mat6NB.setZero();
  CalcPointJacobian6D<double>(model, data, Q, bodyIds[0], bodyFrames[0].r, cache.mat6NA, false);
  CalcPointJacobian6D<double>(model, data, Q, bodyIds[1], bodyFrames[1].r, cache.mat6NB, false);
  cache.mat6NB -= cache.mat6NA;  // relative velocity S - P
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    GSysOutput.row(rowInSystem + i).noalias() =
        axisInBase(cache.stA, T[i]).transpose() * cache.mat6NB;
}

void LoopConstraint::calcGammaData(const Model& model, Data& data, const double, const VectorNd& Q,
                                   const VectorNd& QDot, const MatrixNd&, VectorNd& gammaSysOutput,
                                   ConstraintCache& cache, bool updateKinematics) {
  Internal::checkData("LoopConstraint::calcGammaData", model, data);
  if (updateKinematics) UpdateKinematicsCustom<double>(model, data, &Q, &QDot, &cache.vecNZeros);
  framesInBase(model, data, Q, false, cache.stA, cache.stB);
  const SpatialVector vel_p =
      CalcPointVelocity6D<double>(model, data, Q, QDot, bodyIds[0], bodyFrames[0].r, false);
  const SpatialVector vel_s =
      CalcPointVelocity6D<double>(model, data, Q, QDot, bodyIds[1], bodyFrames[1].r, false);
  const SpatialVector acc_p = CalcPointAcceleration6D<double>(model, data, Q, QDot, cache.vecNZeros,
                                                              bodyIds[0], bodyFrames[0].r, false);
  const SpatialVector acc_s = CalcPointAcceleration6D<double>(model, data, Q, QDot, cache.vecNZeros,
                                                              bodyIds[1], bodyFrames[1].r, false);
  for (unsigned int i = 0; i < sizeOfConstraint; ++i) {
    // RBDL 3.3.1's velocity-product term: the axis' rate is the spatial cross product
    // V_P x a of P's 6D point velocity with the axis (Featherstone eq. 8.30's form).
    const SpatialVector axis = axisInBase(cache.stA, T[i]);
    gammaSysOutput[rowInSystem + i] =
        -axis.dot(acc_s - acc_p) - axisRate(vel_p, axis).dot(vel_s - vel_p);
  }
}

// Row i reads G_i qdot = a_i . dV and G_i qdd - gamma_i = a_i . dA + c_i . dV with
// dV = V_S - V_P, dA = A_S - A_P the 6D point velocities and accelerations at the frame
// origins, a_i = axisInBase(P, T_i) and c_i = axisRate(V_P, a_i). A change of q_j turns and
// moves P by column j of P's Jacobian J_P (zero off P's path), which changes a_i by
// axisChange; c_i changes with V_P and with a_i. G^T lambda = J_S^T W - J_P^T W with
// the wrench W = sum_i lambda_i a_i, which changes likewise.
void LoopConstraint::calcDerivativesData(const Model& model, Data& data, const double,
                                         const VectorNd& Q, const VectorNd& QDot,
                                         const VectorNd& QDDot, const VectorNd& lambda,
                                         ConstraintDerivatives& out, ConstraintCache& cache) {
  Internal::checkData("LoopConstraint::calcDerivativesData", model, data);
  const Eigen::Index n = model.qdot_size;
  framesInBase(model, data, Q, false, cache.stA, cache.stB);
  MatrixNd dVp, dAp, dAp_rate, dVs, dAs, dAs_rate;
  CalcPointAcceleration6DDerivatives(model, data, Q, QDot, QDDot, bodyIds[0], bodyFrames[0].r, dVp,
                                     dAp, dAp_rate, false);
  CalcPointAcceleration6DDerivatives(model, data, Q, QDot, QDDot, bodyIds[1], bodyFrames[1].r, dVs,
                                     dAs, dAs_rate, false);
  MatrixNd& Jp = cache.mat6NA;
  MatrixNd& Js = cache.mat6NB;
  Jp.setZero(), Js.setZero();
  CalcPointJacobian6D<double>(model, data, Q, bodyIds[0], bodyFrames[0].r, Jp, false);
  CalcPointJacobian6D<double>(model, data, Q, bodyIds[1], bodyFrames[1].r, Js, false);
  const SpatialVector Vp =
      CalcPointVelocity6D<double>(model, data, Q, QDot, bodyIds[0], bodyFrames[0].r, false);
  const SpatialVector dV =
      CalcPointVelocity6D<double>(model, data, Q, QDot, bodyIds[1], bodyFrames[1].r, false) - Vp;
  const SpatialVector dA = CalcPointAcceleration6D<double>(model, data, Q, QDot, QDDot, bodyIds[1],
                                                           bodyFrames[1].r, false) -
                           CalcPointAcceleration6D<double>(model, data, Q, QDot, QDDot, bodyIds[0],
                                                           bodyFrames[0].r, false);
  // Position error d = [vee of R's skew part; R_P^T (r_S - r_P)] with R = R_P^T R_S: a
  // change of q_j turns R by [u]x R, u = R_P^T (w_S - w_P), whose skew part's vee is
  // (tr(R) I - R) u / 2, and turns R_P^T by -R_P^T [w_P]x.
  const Matrix3d Rp = cache.stA.E, R = Rp.transpose() * cache.stB.E;
  const Vector3d r_rel = cache.stB.r - cache.stA.r;
  const Matrix3d turn = 0.5 * (R.trace() * Matrix3d::Identity() - R);
  MatrixNd derr(6, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Vector3d w_p = Jp.col(j).head<3>(), w_s = Js.col(j).head<3>();
    derr.col(j) << turn * (Rp.transpose() * (w_s - w_p)),
        Rp.transpose() * (Vector3d(Js.col(j).tail<3>() - Jp.col(j).tail<3>()) - w_p.cross(r_rel));
  }
  SpatialVector wrench = SpatialVector::Zero(), axis_sum = SpatialVector::Zero();
  for (unsigned int i = 0; i < sizeOfConstraint; ++i) {
    const unsigned int row = rowInSystem + i;
    const SpatialVector a = axisInBase(cache.stA, T[i]), c = axisRate(Vp, a);
    wrench += lambda[row] * a;
    axis_sum += lambda[row] * T[i];
    if (positionConstraint[i]) out.derr_dq.row(row).noalias() = T[i].transpose() * derr;
    for (Eigen::Index j = 0; j < n; ++j) {
      const SpatialVector Jp_j = Jp.col(j), Js_j = Js.col(j);
      const SpatialVector da = axisChange(cache.stA, T[i], a, Jp_j);
      const SpatialVector dc = axisRate(SpatialVector(dVp.col(j)), a) + axisRate(Vp, da);
      const SpatialVector ddV = dVs.col(j) - dVp.col(j);
      out.dvel_dq(row, j) = da.dot(dV) + a.dot(ddV);
      out.dacc_dq(row, j) =
          da.dot(dA) + a.dot(SpatialVector(dAs.col(j) - dAp.col(j))) + dc.dot(dV) + c.dot(ddV);
      out.dacc_dqdot(row, j) = a.dot(SpatialVector(dAs_rate.col(j) - dAp_rate.col(j))) +
                               axisRate(Jp_j, a).dot(dV) + c.dot(Js_j - Jp_j);
    }
  }
  MatrixNd dW_dq(6, n), dtau_dq;
  for (Eigen::Index j = 0; j < n; ++j)
    dW_dq.col(j) = axisChange(cache.stA, axis_sum, wrench, Jp.col(j));
  CalcPointJacobian6DTransposeDerivative(model, data, Q, bodyIds[1], bodyFrames[1].r, wrench,
                                         &dW_dq, dtau_dq, false);
  out.dGTlambda_dq += dtau_dq;
  dW_dq = -dW_dq;
  CalcPointJacobian6DTransposeDerivative(model, data, Q, bodyIds[0], bodyFrames[0].r, -wrench,
                                         &dW_dq, dtau_dq, false);
  out.dGTlambda_dq += dtau_dq;
}

void LoopConstraint::calcPositionErrorData(const Model& model, Data& data, const double,
                                           const VectorNd& Q, VectorNd& errSysOutput,
                                           ConstraintCache& cache, bool updateKinematics) {
  Internal::checkData("LoopConstraint::calcPositionErrorData", model, data);
  framesInBase(model, data, Q, updateKinematics, cache.stA, cache.stB);
  // Orientation of S relative to P (P coordinates) and its small-rotation vector.
  const Matrix3d R = cache.stA.E.transpose() * cache.stB.E;
  SpatialVector d;
  d[0] = 0.5 * (R(2, 1) - R(1, 2));
  d[1] = 0.5 * (R(0, 2) - R(2, 0));
  d[2] = 0.5 * (R(1, 0) - R(0, 1));
  d.tail<3>() = cache.stA.E.transpose() * (cache.stB.r - cache.stA.r);
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    errSysOutput[rowInSystem + i] = positionConstraint[i] ? T[i].dot(d) : 0.;
}

void LoopConstraint::calcVelocityErrorData(const Model&, Data&, const double, const VectorNd&,
                                           const VectorNd& QDot, const MatrixNd& GSys,
                                           VectorNd& derrSysOutput, ConstraintCache&, bool) {
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    derrSysOutput[rowInSystem + i] =
        velocityConstraint[i] ? GSys.row(rowInSystem + i).dot(QDot) : 0.;
}

void LoopConstraint::calcConstraintForcesData(
    const Model& model, Data& data, const double, const VectorNd& Q, const VectorNd&,
    const MatrixNd&, const VectorNd& LagrangeMultipliersSys,
    std::vector<unsigned int>& constraintBodiesOutput,
    std::vector<SpatialTransform>& constraintBodyFramesOutput,
    std::vector<SpatialVector>& constraintForcesOutput, ConstraintCache& cache,
    bool resolveAllInRootFrame, bool updateKinematics) {
  Internal::checkData("LoopConstraint::calcConstraintForcesData", model, data);
  framesInBase(model, data, Q, updateKinematics, cache.stA, cache.stB);
  // The wrench on S (base orientation); P receives its opposite.
  SpatialVector F = SpatialVector::Zero();
  for (unsigned int i = 0; i < sizeOfConstraint; ++i)
    F += axisInBase(cache.stA, T[i]) * LagrangeMultipliersSys[rowInSystem + i];
  constraintBodiesOutput.resize(2);
  constraintBodyFramesOutput.resize(2);
  constraintForcesOutput.resize(2);
  if (resolveAllInRootFrame) {
    constraintBodiesOutput = {0, 0};
    constraintBodyFramesOutput[0] = SpatialTransform(Matrix3d::Identity(), cache.stA.r);
    constraintBodyFramesOutput[1] = SpatialTransform(Matrix3d::Identity(), cache.stB.r);
    constraintForcesOutput[0] = -F;
    constraintForcesOutput[1] = F;
    return;
  }
  constraintBodiesOutput = bodyIds;
  constraintBodyFramesOutput = bodyFrames;
  SpatialVector Fp, Fs;
  Fp.head<3>() = -(cache.stA.E.transpose() * F.head<3>());
  Fp.tail<3>() = -(cache.stA.E.transpose() * F.tail<3>());
  Fs.head<3>() = cache.stB.E.transpose() * F.head<3>();
  Fs.tail<3>() = cache.stB.E.transpose() * F.tail<3>();
  constraintForcesOutput[0] = Fp;
  constraintForcesOutput[1] = Fs;
}

}  // namespace RigidBodyDynamics
