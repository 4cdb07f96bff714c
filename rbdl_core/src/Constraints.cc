// Sinew: constraint sets and the constrained dynamics solvers.
#include "rbdl/Constraints.h"

#include <sstream>

#include "rbdl/Dynamics.h"
#include "rbdl/Kinematics.h"
#include "rbdl/rbdl_errors.h"
#include "rbdl/tpl/Common.h"

namespace RigidBodyDynamics {

using namespace Math;

// ============================================================ ConstraintSet

Constraint* ConstraintSet::group(unsigned int groupIndex) const {
  if (groupIndex >= constraints.size()) {
    std::ostringstream msg;
    msg << "ConstraintSet: group index " << groupIndex << " out of range (" << constraints.size()
        << " groups)";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  return constraints[groupIndex].get();
}

namespace {
template <typename Map, typename Key>
unsigned int lookUp(const Map& map, const Key& key, const char* function, const char* what) {
  auto it = map.find(key);
  if (it != map.end()) return it->second;
  std::ostringstream msg;
  msg << "ConstraintSet::" << function << ": no constraint group with " << what << " " << key;
  throw Errors::RBDLInvalidParameterError(msg.str());
}
}  // namespace

unsigned int ConstraintSet::getGroupIndexByName(const char* userDefinedName) {
  return lookUp(nameGroupMap, std::string(userDefinedName ? userDefinedName : ""),
                "getGroupIndexByName", "name");
}
unsigned int ConstraintSet::getGroupIndexById(unsigned int userDefinedId) {
  return lookUp(userDefinedIdGroupMap, userDefinedId, "getGroupIndexById", "user id");
}
unsigned int ConstraintSet::getGroupIndexByAssignedId(unsigned int assignedId) {
  return lookUp(idGroupMap, assignedId, "getGroupIndexByAssignedId", "assigned id");
}
unsigned int ConstraintSet::getGroupAssignedId(unsigned int groupIndex) {
  group(groupIndex);
  for (const auto& entry : idGroupMap)
    if (entry.second == groupIndex) return entry.first;
  throw Errors::RBDLInvalidParameterError("ConstraintSet::getGroupAssignedId: group has no rows");
}

void ConstraintSet::appendRows(unsigned int rows, ConstraintType type,
                               const std::string& row_name) {
  const Eigen::Index n = static_cast<Eigen::Index>(size()) + rows;
  for (unsigned int k = 0; k < rows; ++k) {
    constraintType.push_back(type);
    name.push_back(row_name);
  }
  for (VectorNd* vec : {&err, &errd, &force, &impulse, &v_plus}) {
    const Eigen::Index old = vec->size();
    vec->conservativeResize(n);
    vec->tail(n - old).setZero();
  }
}

namespace {
void checkNotBound(const ConstraintSet& cs, const char* function) {
  if (cs.bound)
    throw Errors::RBDLInvalidParameterError(
        std::string("ConstraintSet::") + function +
        ": the set is already bound; add constraints before Bind (or use Copy())");
}
/// Before the last group (held by `typed` and `all`) is extended: when a
/// Copy() shares it, it is replaced in this set by a private copy, so that
/// the other set keeps the rows it was made with.
template <typename C>
void unshareLastGroup(std::vector<std::shared_ptr<C> >& typed,
                      std::vector<std::shared_ptr<Constraint> >& all) {
  // This set holds the group twice (typed and all); more holders are copies.
  if (typed.back().use_count() <= 2) return;
  auto own = std::make_shared<C>(*typed.back());
  typed.back() = own;
  all.back() = own;
}
}  // namespace

unsigned int ConstraintSet::AddContactConstraint(unsigned int bodyId, const Vector3d& bodyPoint,
                                                 const Vector3d& worldNormal,
                                                 const char* constraintName,
                                                 unsigned int userDefinedId) {
  checkNotBound(*this, "AddContactConstraint");
  const unsigned int row = static_cast<unsigned int>(size());
  const std::string row_name = constraintName ? constraintName : "";
  // Consecutive rows on the same body, point and user id share one point Jacobian.
  const bool extend_last = !contactConstraints.empty() && !constraints.empty() &&
                           constraints.back() == contactConstraints.back() &&
                           contactConstraints.back()->getBodyIds()[0] == bodyId &&
                           (contactConstraints.back()->getBodyFrames()[0].r - bodyPoint).norm() <
                               100. * std::numeric_limits<double>::epsilon() &&
                           contactConstraints.back()->getUserDefinedId() == userDefinedId;
  if (extend_last) {
    unshareLastGroup(contactConstraints, constraints);
    contactConstraints.back()->appendNormalVector(worldNormal);
  } else {
    auto contact = std::make_shared<ContactConstraint>(bodyId, bodyPoint, worldNormal,
                                                       constraintName, userDefinedId);
    contact->addToConstraintSet(row);
    contactConstraints.push_back(contact);
    constraints.push_back(contact);
    if (!row_name.empty()) nameGroupMap.insert({row_name, unsigned(constraints.size() - 1)});
    if (userDefinedId != std::numeric_limits<unsigned int>::max())
      userDefinedIdGroupMap.insert({userDefinedId, unsigned(constraints.size() - 1)});
  }
  appendRows(1, ConstraintTypeContact, row_name);
  idGroupMap[row] = static_cast<unsigned int>(constraints.size() - 1);
  return row;
}

unsigned int ConstraintSet::AddLoopConstraint(
    unsigned int bodyIdPredecessor, unsigned int bodyIdSuccessor,
    const SpatialTransform& XPredecessor, const SpatialTransform& XSuccessor,
    const SpatialVector& constraintAxisInPredecessor, bool enableBaumgarteStabilization,
    double stabilizationTimeConstant, const char* constraintName, unsigned int userDefinedId) {
  checkNotBound(*this, "AddLoopConstraint");
  const unsigned int row = static_cast<unsigned int>(size());
  const std::string row_name = constraintName ? constraintName : "";
  const auto sameFrame = [](const SpatialTransform& a, const SpatialTransform& b) {
    const double tol = 100. * std::numeric_limits<double>::epsilon();
    return (a.E - b.E).cwiseAbs().maxCoeff() < tol && (a.r - b.r).cwiseAbs().maxCoeff() < tol;
  };
  bool extend_last = false;
  if (!loopConstraints.empty() && !constraints.empty() &&
      constraints.back() == loopConstraints.back()) {
    LoopConstraint& last = *loopConstraints.back();
    extend_last =
        last.getBodyIds()[0] == bodyIdPredecessor && last.getBodyIds()[1] == bodyIdSuccessor &&
        sameFrame(last.getBodyFrames()[0], XPredecessor) &&
        sameFrame(last.getBodyFrames()[1], XSuccessor) && last.getUserDefinedId() == userDefinedId;
  }
  if (extend_last) {
    unshareLastGroup(loopConstraints, constraints);
    loopConstraints.back()->appendConstraintAxis(constraintAxisInPredecessor);
  } else {
    auto loop = std::make_shared<LoopConstraint>(
        bodyIdPredecessor, bodyIdSuccessor, XPredecessor, XSuccessor, constraintAxisInPredecessor,
        enableBaumgarteStabilization, stabilizationTimeConstant, constraintName, userDefinedId);
    loop->addToConstraintSet(row);
    loopConstraints.push_back(loop);
    constraints.push_back(loop);
    if (!row_name.empty()) nameGroupMap.insert({row_name, unsigned(constraints.size() - 1)});
    if (userDefinedId != std::numeric_limits<unsigned int>::max())
      userDefinedIdGroupMap.insert({userDefinedId, unsigned(constraints.size() - 1)});
  }
  appendRows(1, ConstraintTypeLoop, row_name);
  idGroupMap[row] = static_cast<unsigned int>(constraints.size() - 1);
  return row;
}

unsigned int ConstraintSet::AddCustomConstraint(std::shared_ptr<Constraint> customConstraint) {
  checkNotBound(*this, "AddCustomConstraint");
  if (!customConstraint)
    throw Errors::RBDLInvalidParameterError("ConstraintSet::AddCustomConstraint: NULL constraint");
  const unsigned int rows = customConstraint->getConstraintSize();
  if (rows == 0)
    throw Errors::RBDLInvalidParameterError(
        std::string("ConstraintSet::AddCustomConstraint: constraint '") +
        customConstraint->getName() + "' has no rows");
  const std::string row_name = customConstraint->getName();
  const unsigned int group_index = static_cast<unsigned int>(constraints.size());
  if (!row_name.empty() && !nameGroupMap.insert({row_name, group_index}).second)
    throw Errors::RBDLInvalidParameterError("ConstraintSet::AddCustomConstraint: the name '" +
                                            row_name + "' is already used");
  const unsigned int user_id = customConstraint->getUserDefinedId();
  if (user_id != std::numeric_limits<unsigned int>::max() &&
      !userDefinedIdGroupMap.insert({user_id, group_index}).second) {
    nameGroupMap.erase(row_name);
    throw Errors::RBDLInvalidParameterError("ConstraintSet::AddCustomConstraint: the user id " +
                                            std::to_string(user_id) + " is already used");
  }
  const unsigned int first_row = static_cast<unsigned int>(size());
  customConstraint->addToConstraintSet(first_row);
  constraints.push_back(customConstraint);
  appendRows(rows, ConstraintTypeCustom, row_name);
  for (unsigned int k = 0; k < rows; ++k)
    idGroupMap[first_row + k] = group_index;
  return first_row + rows - 1;
}

bool ConstraintSet::Bind(const Model& model) {
  if (bound)
    throw Errors::RBDLInvalidParameterError(
        "ConstraintSet::Bind: the set is already bound (bind a Copy() for another model)");
  if (size() == 0)
    throw Errors::RBDLInvalidParameterError("ConstraintSet::Bind: the set has no constraints");
  for (const auto& constraint : constraints)
    constraint->bind(model);
  const unsigned int n = model.qdot_size;
  const unsigned int nc = static_cast<unsigned int>(size());
  const size_t nb = model.mBodies.size();
  cache.vecNZeros = VectorNd::Zero(n);
  for (VectorNd* vec : {&cache.vecNA, &cache.vecNB, &cache.vecNC, &cache.vecND})
    *vec = VectorNd::Zero(n);
  for (MatrixNd* mat : {&cache.mat3NA, &cache.mat3NB, &cache.mat3NC, &cache.mat3ND})
    *mat = MatrixNd::Zero(3, n);
  for (MatrixNd* mat : {&cache.mat6NA, &cache.mat6NB, &cache.mat6NC, &cache.mat6ND})
    *mat = MatrixNd::Zero(6, n);
  H = MatrixNd::Zero(n, n);
  C = VectorNd::Zero(n);
  gamma = VectorNd::Zero(nc);
  G = MatrixNd::Zero(nc, n);
  A = MatrixNd::Zero(n + nc, n + nc);
  b = VectorNd::Zero(n + nc);
  x = VectorNd::Zero(n + nc);
  // S, P and W belong to SetActuationMap and survive Bind (and Copy).
  GT_qr_Q = MatrixNd::Zero(n, n);
  Y = MatrixNd::Zero(n, nc);
  Z = MatrixNd::Zero(n, n > nc ? n - nc : 0);
  qddot_y = VectorNd::Zero(n);
  qddot_z = VectorNd::Zero(n);
  K = MatrixNd::Zero(nc, nc);
  a = VectorNd::Zero(nc);
  QDDot_t = VectorNd::Zero(n);
  QDDot_0 = VectorNd::Zero(n);
  f_t.assign(nc, SpatialVector::Zero());
  point_accel_0.assign(nc, Vector3d::Zero());
  f_ext_constraints.assign(nb, SpatialVector::Zero());
  d_pA.assign(nb, SpatialVector::Zero());
  d_a.assign(nb, SpatialVector::Zero());
  d_U.assign(nb, SpatialVector::Zero());
  d_u = VectorNd::Zero(nb);
  d_d = VectorNd::Zero(nb);
  d_IA.assign(nb, SpatialMatrix::Identity());
  d_multdof3_u.assign(nb, Vector3d::Zero());
  bound_qdot_size = n;
  bound_body_count = nb;
  bound = true;
  return true;
}

void ConstraintSet::SetActuationMap(const Model& model, const std::vector<bool>& actuatedDof) {
  if (actuatedDof.size() != model.qdot_size) {
    std::ostringstream msg;
    msg << "ConstraintSet::SetActuationMap: actuatedDof has " << actuatedDof.size()
        << " entries, expected " << model.qdot_size << " (model.qdot_size)";
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  const unsigned int n = model.qdot_size;
  unsigned int na = 0;
  for (bool actuated : actuatedDof)
    na += actuated;
  const unsigned int nu = n - na;
  const unsigned int nc = static_cast<unsigned int>(size());
  S = MatrixNd::Zero(na, n);
  P = MatrixNd::Zero(nu, n);
  for (unsigned int i = 0, ja = 0, ju = 0; i < n; ++i) {
    if (actuatedDof[i])
      S(ja++, i) = 1.;
    else
      P(ju++, i) = 1.;
  }
  W = MatrixNd::Zero(na, na);
  Winv = MatrixNd::Zero(na, na);
  WinvSC = VectorNd::Zero(na);
  u = VectorNd::Zero(na);
  v = VectorNd::Zero(nu);
  F = MatrixNd::Zero(n, n);
  Ful = MatrixNd::Zero(na, na);
  Fur = MatrixNd::Zero(na, nu);
  Fll = MatrixNd::Zero(nu, na);
  Flr = MatrixNd::Zero(nu, nu);
  g = VectorNd::Zero(n);
  Ru = MatrixNd::Zero(nc, nc);
  py = VectorNd::Zero(nc);
  pz = VectorNd::Zero(n > nc ? n - nc : 0);
  GT = MatrixNd::Zero(n, nc);
  GTu = MatrixNd::Zero(na, nc);
  GTl = MatrixNd::Zero(nu, nc);
  GPT = MatrixNd::Zero(nc, nu);
}

void ConstraintSet::clear() {
  for (VectorNd* vec : {&force, &impulse, &C, &gamma, &b, &x, &QDDot_t, &a, &QDDot_0, &d_u})
    vec->setZero();
  for (MatrixNd* mat : {&H, &G, &A, &K})
    mat->setZero();
  A_lu = Eigen::PartialPivLU<MatrixNd>();
  cache.vecNZeros.setZero();
  for (VectorNd* vec : {&cache.vecNA, &cache.vecNB, &cache.vecNC, &cache.vecND})
    vec->setZero();
  for (MatrixNd* mat : {&cache.mat3NA, &cache.mat3NB, &cache.mat3NC, &cache.mat3ND, &cache.mat6NA,
                        &cache.mat6NB, &cache.mat6NC, &cache.mat6ND})
    mat->setZero();
  for (auto& p : point_accel_0)
    p.setZero();
  for (auto* list : {&f_t, &f_ext_constraints, &d_pA, &d_a})
    for (auto& f : *list)
      f.setZero();
}

namespace {

/// Raised by the kernels when the constraint system is singular, so that the
/// solvers can name the dependent row (other errors pass through unchanged).
class SingularConstraintSystem : public Errors::RBDLInvalidParameterError {
 public:
  using Errors::RBDLInvalidParameterError::RBDLInvalidParameterError;
};

/// A set must be bound, and bound to a model of this size.
void checkBound(const char* function, const Model& model, const ConstraintSet& CS);

/// checkBound, and a Data made for the model.
void checkBound(const char* function, const Model& model, Data& data, const ConstraintSet& CS) {
  Internal::checkData(function, model, data);
  checkBound(function, model, CS);
}

void checkBound(const char* function, const Model& model, const ConstraintSet& CS) {
  if (!CS.bound)
    throw Errors::RBDLInvalidParameterError(std::string(function) +
                                            ": the constraint set is used before Bind(model)");
  if (CS.bound_qdot_size != model.qdot_size || CS.bound_body_count != model.mBodies.size()) {
    std::ostringstream msg;
    msg << function << ": the model changed since the constraint set was bound (bound for "
        << CS.bound_qdot_size << " DoF and " << CS.bound_body_count << " bodies, the model has "
        << model.qdot_size << " DoF and " << model.mBodies.size() << " bodies); bind a Copy()";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
}

/// Name of the group of a row, for messages.
std::string rowDescription(ConstraintSet& CS, unsigned int row) {
  const unsigned int g = CS.getGroupIndexByAssignedId(row);
  std::ostringstream out;
  out << "row " << row << " (group " << g;
  const std::string group_name = CS.getGroupName(g);
  if (!group_name.empty()) out << " '" << group_name << "'";
  out << ")";
  return out.str();
}

/// Throws when G has dependent rows, naming the first one that depends on
/// the rows before it.
[[noreturn]] void throwRankDeficient(const char* function, ConstraintSet& CS) {
  std::ostringstream msg;
  msg << function
      << ": the constraint Jacobian is rank deficient (redundant or conflicting "
         "constraints)";
  for (unsigned int rows = 1; rows <= CS.G.rows(); ++rows) {
    Eigen::FullPivLU<MatrixNd> lu(CS.G.topRows(rows));
    if (lu.rank() < static_cast<Eigen::Index>(rows)) {
      msg << ": " << rowDescription(CS, rows - 1) << " depends on the rows before it";
      break;
    }
  }
  throw Errors::RBDLInvalidParameterError(msg.str());
}

/// True when the smallest of the (absolute) pivots is not negligible against the largest.
bool pivotsNonSingular(const VectorNd& pivots) {
  const VectorNd magnitudes = pivots.cwiseAbs();
  return magnitudes.size() == 0 || magnitudes.minCoeff() > 1e-13 * magnitudes.maxCoeff();
}

/// Solves A x = b with the chosen dense solver. Returns false when a solver
/// that needs a regular matrix (all but ColPivHouseholderQR, which is rank
/// revealing and returns a least-squares solution) finds it singular. With
/// `lu_out`, a partial-pivoting LU is computed there and kept.
bool solveLinearSystem(const char* function, const MatrixNd& A_mat, const VectorNd& b_vec,
                       VectorNd& x_vec, LinearSolver solver,
                       Eigen::PartialPivLU<MatrixNd>* lu_out = nullptr) {
  if (A_mat.rows() != b_vec.size() || A_mat.cols() != A_mat.rows()) {
    std::ostringstream msg;
    msg << function << ": system of size " << A_mat.rows() << " x " << A_mat.cols()
        << " with right-hand side of size " << b_vec.size();
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  switch (solver) {
    case LinearSolverPartialPivLU: {
      Eigen::PartialPivLU<MatrixNd> local;
      Eigen::PartialPivLU<MatrixNd>& lu = lu_out ? *lu_out : local;
      lu.compute(A_mat);
      x_vec = lu.solve(b_vec);
      return pivotsNonSingular(lu.matrixLU().diagonal());
    }
    case LinearSolverColPivHouseholderQR:
      x_vec = A_mat.colPivHouseholderQr().solve(b_vec);
      return true;
    case LinearSolverHouseholderQR: {
      const Eigen::HouseholderQR<MatrixNd> qr(A_mat);
      x_vec = qr.solve(b_vec);
      return pivotsNonSingular(qr.matrixQR().diagonal());
    }
    case LinearSolverLLT: {
      const Eigen::LLT<MatrixNd> llt(A_mat);
      x_vec = llt.solve(b_vec);
      return llt.info() == Eigen::Success && pivotsNonSingular(llt.matrixLLT().diagonal());
    }
    default: {
      std::ostringstream msg;
      msg << function << ": unsupported linear solver " << solver;
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
  }
}

/// True when x solves A x = b to a relative residual of 1e-8.
bool solves(const MatrixNd& A_mat, const VectorNd& x_vec, const VectorNd& b_vec) {
  if (!x_vec.allFinite()) return false;
  return (A_mat * x_vec - b_vec).norm() <= 1e-8 * (1. + A_mat.norm() * x_vec.norm() + b_vec.norm());
}

void checkStateArguments(const char* function, const Model& model, const VectorNd& Q,
                         const VectorNd* QDot, const VectorNd* Tau) {
  Internal::checkQ(function, model, Q);
  if (QDot) Internal::checkQDot(function, model, *QDot, "QDot");
  if (Tau) Internal::checkQDot(function, model, *Tau, "Tau");
}

void prepareOutput(VectorNd& out, unsigned int n) {
  if (out.size() != n) out.resize(n);
}

}  // namespace

// ============================================================ system functions

void CalcConstraintsPositionError(const Model& model, Data& data, const VectorNd& Q,
                                  ConstraintSet& CS, VectorNd& errOutput, bool update_kinematics) {
  const char* fn = "CalcConstraintsPositionError";
  checkBound(fn, model, data, CS);
  checkStateArguments(fn, model, Q, nullptr, nullptr);
  prepareOutput(errOutput, static_cast<unsigned int>(CS.size()));
  if (update_kinematics) UpdateKinematicsCustom<double>(model, data, &Q, nullptr, nullptr);
  for (const auto& constraint : CS.constraints)
    constraint->calcPositionErrorData(model, data, 0., Q, errOutput, CS.cache, false);
}

void CalcConstraintsJacobian(const Model& model, Data& data, const VectorNd& Q, ConstraintSet& CS,
                             MatrixNd& GOutput, bool update_kinematics) {
  const char* fn = "CalcConstraintsJacobian";
  checkBound(fn, model, data, CS);
  checkStateArguments(fn, model, Q, nullptr, nullptr);
  if (GOutput.rows() != static_cast<Eigen::Index>(CS.size()) || GOutput.cols() != model.qdot_size)
    GOutput = MatrixNd::Zero(CS.size(), model.qdot_size);
  if (update_kinematics) UpdateKinematicsCustom<double>(model, data, &Q, nullptr, nullptr);
  for (const auto& constraint : CS.constraints)
    constraint->calcConstraintJacobianData(model, data, 0., Q, CS.cache.vecNZeros, GOutput,
                                           CS.cache, false);
}

void CalcConstraintsVelocityError(const Model& model, Data& data, const VectorNd& Q,
                                  const VectorNd& QDot, ConstraintSet& CS, VectorNd& errOutput,
                                  bool update_kinematics) {
  const char* fn = "CalcConstraintsVelocityError";
  checkBound(fn, model, data, CS);
  checkStateArguments(fn, model, Q, &QDot, nullptr);
  prepareOutput(errOutput, static_cast<unsigned int>(CS.size()));
  if (update_kinematics) UpdateKinematicsCustom<double>(model, data, &Q, &QDot, nullptr);
  CalcConstraintsJacobian(model, data, Q, CS, CS.G, false);
  for (const auto& constraint : CS.constraints)
    constraint->calcVelocityErrorData(model, data, 0., Q, QDot, CS.G, errOutput, CS.cache, false);
}

void CalcConstraintsDerivatives(const Model& model, Data& data, const VectorNd& Q,
                                const VectorNd& QDot, const VectorNd& QDDot, const VectorNd& lambda,
                                ConstraintSet& CS, ConstraintDerivatives& out,
                                bool update_kinematics) {
  const char* fn = "CalcConstraintsDerivatives";
  checkBound(fn, model, data, CS);
  checkStateArguments(fn, model, Q, &QDot, nullptr);
  Internal::checkQDot(fn, model, QDDot, "QDDot");
  const Eigen::Index m = static_cast<Eigen::Index>(CS.size()), n = model.qdot_size;
  Internal::checkState(fn, "lambda", lambda, m, "CS.size()");
  for (const auto& constraint : CS.constraints)
    if (constraint->isBaumgarteStabilizationEnabled()) {
      std::ostringstream msg;
      msg << fn << ": constraint group '" << constraint->getName() << "' (first row "
          << constraint->getConstraintIndex()
          << ") has Baumgarte stabilisation enabled; its gamma then depends on the position "
             "and velocity errors, whose derivatives are not implemented";
      throw Errors::RBDLMissingImplementationError(msg.str());
    }
  out.dGTlambda_dq = MatrixNd::Zero(n, n);
  out.dacc_dq = MatrixNd::Zero(m, n);
  out.dacc_dqdot = MatrixNd::Zero(m, n);
  out.dvel_dq = MatrixNd::Zero(m, n);
  out.derr_dq = MatrixNd::Zero(m, n);
  if (update_kinematics) UpdateKinematicsCustom<double>(model, data, &Q, &QDot, &QDDot);
  for (const auto& constraint : CS.constraints)
    constraint->calcDerivativesData(model, data, 0., Q, QDot, QDDot, lambda, out, CS.cache);
}

namespace {
/// gamma of every group, from the velocity-product accelerations in data.a,
/// plus the Baumgarte terms of the groups that have them enabled.
void assembleGamma(const Model& model, Data& data, const VectorNd& Q, const VectorNd& QDot,
                   ConstraintSet& CS) {
  CS.QDDot_0.setZero();
  UpdateKinematicsCustom<double>(model, data, nullptr, nullptr, &CS.QDDot_0);
  for (const auto& constraint : CS.constraints) {
    constraint->calcGammaData(model, data, 0., Q, QDot, CS.G, CS.gamma, CS.cache, false);
    if (constraint->isBaumgarteStabilizationEnabled())
      constraint->addInBaumgarteStabilizationForces(CS.err, CS.errd, CS.gamma);
  }
}
}  // namespace

void CalcConstrainedSystemVariables(const Model& model, Data& data, const VectorNd& Q,
                                    const VectorNd& QDot, const VectorNd& Tau, ConstraintSet& CS,
                                    bool update_kinematics,
                                    const std::vector<SpatialVector>* f_ext) {
  const char* fn = "CalcConstrainedSystemVariables";
  checkBound(fn, model, data, CS);
  checkStateArguments(fn, model, Q, &QDot, &Tau);
  // C and H need the kinematics of (Q, QDot) in any case; update_kinematics
  // is accepted for RBDL compatibility.
  (void)update_kinematics;
  NonlinearEffects<double>(model, data, Q, QDot, CS.C, f_ext);
  CS.H.setZero();
  CompositeRigidBodyAlgorithm<double>(model, data, Q, CS.H, false);
  CalcConstraintsJacobian(model, data, Q, CS, CS.G, false);
  CalcConstraintsPositionError(model, data, Q, CS, CS.err, false);
  for (const auto& constraint : CS.constraints)
    constraint->calcVelocityErrorData(model, data, 0., Q, QDot, CS.G, CS.errd, CS.cache, false);
  assembleGamma(model, data, Q, QDot, CS);
}

namespace {
/// The KKT matrix is indefinite: Cholesky cannot factor it.
void rejectLLTForKKT(const char* function, LinearSolver linear_solver) {
  if (linear_solver == LinearSolverLLT)
    throw Errors::RBDLInvalidParameterError(
        std::string(function) +
        ": LinearSolverLLT needs a positive-definite matrix, but the KKT system [H G^T; G 0] is "
        "indefinite; use PartialPivLU, ColPivHouseholderQR or HouseholderQR");
}

/// Assembles [H G^T; G 0] x = [c; gamma] and solves it; false if singular.
bool assembleAndSolveKKT(const MatrixNd& H, const MatrixNd& G, const VectorNd& c,
                         const VectorNd& gamma, MatrixNd& A, VectorNd& b, VectorNd& x,
                         LinearSolver linear_solver,
                         Eigen::PartialPivLU<MatrixNd>* lu_out = nullptr) {
  rejectLLTForKKT("SolveConstrainedSystemDirect", linear_solver);
  const Eigen::Index n = H.rows(), nc = G.rows();
  A.resize(n + nc, n + nc);
  A.topLeftCorner(n, n) = H;
  A.topRightCorner(n, nc) = G.transpose();
  A.bottomLeftCorner(nc, n) = G;
  A.bottomRightCorner(nc, nc).setZero();
  b.resize(n + nc);
  b << c, gamma;
  return solveLinearSystem("SolveConstrainedSystemDirect", A, b, x, linear_solver, lu_out);
}

bool solveKKT(ConstraintSet& CS, const VectorNd& c, const VectorNd& rhs) {
  return assembleAndSolveKKT(CS.H, CS.G, c, rhs, CS.A, CS.b, CS.x, CS.linear_solver, &CS.A_lu);
}
}  // namespace

void SolveConstrainedSystemDirect(MatrixNd& H, const MatrixNd& G, const VectorNd& c,
                                  const VectorNd& gamma, VectorNd& lambda, MatrixNd& A, VectorNd& b,
                                  VectorNd& x, LinearSolver& linear_solver) {
  if (!assembleAndSolveKKT(H, G, c, gamma, A, b, x, linear_solver))
    throw Errors::RBDLInvalidParameterError(
        "SolveConstrainedSystemDirect: the KKT matrix is singular (redundant constraints)");
  lambda = -x.tail(G.rows());
}

void SolveConstrainedSystemRangeSpaceSparse(Model& model, MatrixNd& H, const MatrixNd& G,
                                            const VectorNd& c, const VectorNd& gamma,
                                            VectorNd& qddot, VectorNd& lambda, MatrixNd& K,
                                            VectorNd& a, LinearSolver linear_solver) {
  (void)linear_solver;  // K is symmetric positive definite: always Cholesky.
  const Model& cmodel = model;
  SparseFactorizeLTL(cmodel, H);
  const Eigen::Index nc = G.rows();
  // Y = L^-T G^T, z = L^-T c, K = Y^T Y = G H^-1 G^T, a = gamma - Y^T z.
  MatrixNd Ymat(G.cols(), nc);
  for (Eigen::Index i = 0; i < nc; ++i) {
    VectorNd column = G.row(i).transpose();
    SparseSolveLTx(cmodel, H, column);
    Ymat.col(i) = column;
  }
  VectorNd z = c;
  SparseSolveLTx(cmodel, H, z);
  K = Ymat.transpose() * Ymat;
  a = gamma - Ymat.transpose() * z;
  Eigen::LLT<MatrixNd> llt(K);
  if (llt.info() != Eigen::Success || !pivotsNonSingular(llt.matrixLLT().diagonal()))
    throw SingularConstraintSystem(
        "SolveConstrainedSystemRangeSpaceSparse: G H^-1 G^T is singular (redundant constraints)");
  lambda = llt.solve(a);
  qddot = c + G.transpose() * lambda;
  SparseSolveLTx(cmodel, H, qddot);
  SparseSolveLx(cmodel, H, qddot);
}

namespace {

/// The null-space solve for a rank-deficient G (redundant loop closures, as
/// planar linkages with spatial loop constraints have): a rank-revealing QR
/// of G^T gives Y (n x rank) spanning the range of G^T and Z (n x (n - rank))
/// spanning the whole null space of G, so qddot is the unique constrained
/// motion; lambda is a least-squares solution of G^T lambda = H qddot - c
/// (redundant constraints do not determine it).
void solveNullSpaceRankDeficient(const MatrixNd& H, const MatrixNd& G, const VectorNd& c,
                                 const VectorNd& gamma, VectorNd& qddot, VectorNd& lambda,
                                 MatrixNd& Y, MatrixNd& Z, VectorNd& qddot_y, VectorNd& qddot_z) {
  const Eigen::Index n = H.rows();
  Eigen::ColPivHouseholderQR<MatrixNd> qr(G.transpose());
  qr.setThreshold(1e-13);  // as pivotsNonSingular: rows dependent up to round-off
  const Eigen::Index rank = qr.rank();
  const MatrixNd Q = qr.householderQ();
  Y = Q.leftCols(rank);
  Z = Q.rightCols(n - rank);
  const MatrixNd GY = G * Y;  // full column rank
  qddot_y = GY.colPivHouseholderQr().solve(gamma);
  if (!solves(GY, qddot_y, gamma))
    throw SingularConstraintSystem(
        "SolveConstrainedSystemNullSpace: the constraint Jacobian is rank deficient and its "
        "rows conflict");
  const MatrixNd ZHZ = Z.transpose() * H * Z;
  qddot_z = ZHZ.llt().solve(Z.transpose() * (c - H * Y * qddot_y));
  qddot = Y * qddot_y + Z * qddot_z;
  lambda = G.transpose().colPivHouseholderQr().solve(H * qddot - c);
}

}  // namespace

void SolveConstrainedSystemNullSpace(MatrixNd& H, const MatrixNd& G, const VectorNd& c,
                                     const VectorNd& gamma, VectorNd& qddot, VectorNd& lambda,
                                     MatrixNd& Y, MatrixNd& Z, VectorNd& qddot_y, VectorNd& qddot_z,
                                     LinearSolver& linear_solver) {
  const Eigen::Index n = H.rows(), nc = G.rows();
  // As RBDL, ColPivHouseholderQR (rank revealing) solves redundant systems;
  // the solvers that need a regular matrix refuse them.
  const bool rank_revealing = linear_solver == LinearSolverColPivHouseholderQR;
  if (nc > n) {
    if (!rank_revealing)
      throw SingularConstraintSystem(
          "SolveConstrainedSystemNullSpace: more constraint rows than degrees of freedom");
    solveNullSpaceRankDeficient(H, G, c, gamma, qddot, lambda, Y, Z, qddot_y, qddot_z);
    return;
  }
  // A triangular system: LLT does not apply, LU does.
  const LinearSolver square_solver =
      linear_solver == LinearSolverLLT ? LinearSolverPartialPivLU : linear_solver;
  // G^T = Q [R; 0]: Y spans the range of G^T, Z its null space.
  const Eigen::HouseholderQR<MatrixNd> qr(G.transpose());
  if (!pivotsNonSingular(qr.matrixQR().diagonal().head(nc))) {
    if (!rank_revealing)
      throw SingularConstraintSystem(
          "SolveConstrainedSystemNullSpace: the constraint Jacobian is rank deficient");
    solveNullSpaceRankDeficient(H, G, c, gamma, qddot, lambda, Y, Z, qddot_y, qddot_z);
    return;
  }
  const MatrixNd Q = qr.householderQ();
  Y = Q.leftCols(nc);
  Z = Q.rightCols(n - nc);
  const MatrixNd GY = G * Y;  // = R^T
  solveLinearSystem("SolveConstrainedSystemNullSpace", GY, gamma, qddot_y, square_solver);
  if (!solves(GY, qddot_y, gamma))
    throw SingularConstraintSystem(
        "SolveConstrainedSystemNullSpace: the constraint Jacobian is rank deficient");
  const MatrixNd ZHZ = Z.transpose() * H * Z;
  qddot_z = ZHZ.llt().solve(Z.transpose() * (c - H * Y * qddot_y));
  qddot = Y * qddot_y + Z * qddot_z;
  // Y^T G^T lambda = R lambda = Y^T (H qddot - c), with R = (G Y)^T.
  const VectorNd rhs = Y.transpose() * (H * qddot - c);
  const MatrixNd Rmat = GY.transpose();
  solveLinearSystem("SolveConstrainedSystemNullSpace", Rmat, rhs, lambda, square_solver);
}

namespace {

enum class ConstrainedSolver { Direct, RangeSpaceSparse, NullSpace };

void forwardDynamicsConstraints(const char* fn, ConstrainedSolver solver, const Model& model,
                                Data& data, const VectorNd& Q, const VectorNd& QDot,
                                const VectorNd& Tau, ConstraintSet& CS, VectorNd& QDDotOutput,
                                bool update_kinematics, const std::vector<SpatialVector>* f_ext) {
  CalcConstrainedSystemVariables(model, data, Q, QDot, Tau, CS, update_kinematics, f_ext);
  prepareOutput(QDDotOutput, model.qdot_size);
  const VectorNd c = Tau - CS.C;
  const unsigned int n = model.qdot_size;
  switch (solver) {
    case ConstrainedSolver::Direct: {
      if (!solveKKT(CS, c, CS.gamma) || !solves(CS.A, CS.x, CS.b)) throwRankDeficient(fn, CS);
      CS.force = -CS.x.tail(CS.size());
      QDDotOutput = CS.x.head(n);
      break;
    }
    case ConstrainedSolver::RangeSpaceSparse: {
      try {
        SolveConstrainedSystemRangeSpaceSparse(const_cast<Model&>(model), CS.H, CS.G, c, CS.gamma,
                                               QDDotOutput, CS.force, CS.K, CS.a, CS.linear_solver);
      } catch (const SingularConstraintSystem&) {
        throwRankDeficient(fn, CS);
      }
      break;
    }
    case ConstrainedSolver::NullSpace: {
      try {
        SolveConstrainedSystemNullSpace(CS.H, CS.G, c, CS.gamma, QDDotOutput, CS.force, CS.Y, CS.Z,
                                        CS.qddot_y, CS.qddot_z, CS.linear_solver);
      } catch (const SingularConstraintSystem&) {
        throwRankDeficient(fn, CS);
      }
      break;
    }
  }
  if (!QDDotOutput.allFinite()) throwRankDeficient(fn, CS);
}

}  // namespace

void ForwardDynamicsConstraintsDirect(const Model& model, Data& data, const VectorNd& Q,
                                      const VectorNd& QDot, const VectorNd& Tau, ConstraintSet& CS,
                                      VectorNd& QDDotOutput, bool update_kinematics,
                                      const std::vector<SpatialVector>* f_ext) {
  forwardDynamicsConstraints("ForwardDynamicsConstraintsDirect", ConstrainedSolver::Direct, model,
                             data, Q, QDot, Tau, CS, QDDotOutput, update_kinematics, f_ext);
}

void ForwardDynamicsConstraintsRangeSpaceSparse(const Model& model, Data& data, const VectorNd& Q,
                                                const VectorNd& QDot, const VectorNd& Tau,
                                                ConstraintSet& CS, VectorNd& QDDotOutput,
                                                bool update_kinematics,
                                                const std::vector<SpatialVector>* f_ext) {
  forwardDynamicsConstraints("ForwardDynamicsConstraintsRangeSpaceSparse",
                             ConstrainedSolver::RangeSpaceSparse, model, data, Q, QDot, Tau, CS,
                             QDDotOutput, update_kinematics, f_ext);
}

void ForwardDynamicsConstraintsNullSpace(const Model& model, Data& data, const VectorNd& Q,
                                         const VectorNd& QDot, const VectorNd& Tau,
                                         ConstraintSet& CS, VectorNd& QDDotOutput,
                                         bool update_kinematics,
                                         const std::vector<SpatialVector>* f_ext) {
  forwardDynamicsConstraints("ForwardDynamicsConstraintsNullSpace", ConstrainedSolver::NullSpace,
                             model, data, Q, QDot, Tau, CS, QDDotOutput, update_kinematics, f_ext);
}

// Kokkevis' method: unconstrained ABA, then one O(n) articulated-body solve
// H^-1 G_i^T per contact row for the operational-space inertia K = G H^-1 G^T.
void ForwardDynamicsContactsKokkevis(const Model& model, Data& data, const VectorNd& Q,
                                     const VectorNd& QDot, const VectorNd& Tau, ConstraintSet& CS,
                                     VectorNd& QDDotOutput) {
  const char* fn = "ForwardDynamicsContactsKokkevis";
  checkBound(fn, model, data, CS);
  checkStateArguments(fn, model, Q, &QDot, &Tau);
  if (CS.constraints.size() != CS.contactConstraints.size())
    throw Errors::RBDLInvalidParameterError(
        std::string(fn) +
        ": the set contains loop or custom constraints; Kokkevis' method "
        "handles contact constraints only (use a ForwardDynamicsConstraints* "
        "solver)");
  prepareOutput(QDDotOutput, model.qdot_size);
  const unsigned int nc = static_cast<unsigned int>(CS.size());
  // G, errors and gamma at (Q, QDot).
  UpdateKinematicsCustom<double>(model, data, &Q, &QDot, nullptr);
  CalcConstraintsJacobian(model, data, Q, CS, CS.G, false);
  CalcConstraintsPositionError(model, data, Q, CS, CS.err, false);
  for (const auto& constraint : CS.constraints)
    constraint->calcVelocityErrorData(model, data, 0., Q, QDot, CS.G, CS.errd, CS.cache, false);
  assembleGamma(model, data, Q, QDot, CS);
  // Unconstrained accelerations, then the response to each unit contact force.
  ForwardDynamics<double>(model, data, Q, QDot, Tau, CS.QDDot_0, nullptr);
  MatrixNd response(model.qdot_size, nc);
  for (unsigned int i = 0; i < nc; ++i) {
    CS.cache.vecNA = CS.G.row(i).transpose();
    CalcMInvTimesTau<double>(model, data, Q, CS.cache.vecNA, CS.QDDot_t, i == 0);
    response.col(i) = CS.QDDot_t;
  }
  CS.K = CS.G * response;
  CS.a = CS.gamma - CS.G * CS.QDDot_0;
  if (!solveLinearSystem(fn, CS.K, CS.a, CS.force, CS.linear_solver) ||
      !solves(CS.K, CS.force, CS.a))
    throwRankDeficient(fn, CS);
  QDDotOutput = CS.QDDot_0 + response * CS.force;
}

bool CalcAssemblyQ(Model& model, VectorNd QInit, ConstraintSet& CS, VectorNd& QOutput,
                   const VectorNd& weights, double tolerance, unsigned int max_iter) {
  const char* fn = "CalcAssemblyQ";
  checkBound(fn, model, CS);
  checkStateArguments(fn, model, QInit, nullptr, nullptr);
  if (weights.size() != model.qdot_size) {
    std::ostringstream msg;
    msg << fn << ": weights has " << weights.size() << " entries, expected " << model.qdot_size
        << " (model.qdot_size)";
    throw Errors::RBDLDofMismatchError(msg.str());
  }
  if (!(tolerance > 0.))
    throw Errors::RBDLInvalidParameterError("CalcAssemblyQ: tolerance must be positive");
  const unsigned int n = model.qdot_size, nc = static_cast<unsigned int>(CS.size());
  // Minimum weighted step d with G d = -e (Newton on the position constraints).
  MatrixNd A_mat = MatrixNd::Zero(n + nc, n + nc);
  A_mat.topLeftCorner(n, n) = weights.asDiagonal();
  VectorNd rhs = VectorNd::Zero(n + nc), sol(n + nc), e(nc);
  CalcConstraintsPositionError(model, QInit, CS, e, true);
  if (e.norm() < tolerance) {
    QOutput = QInit;
    return true;
  }
  for (unsigned int it = 0; it < max_iter; ++it) {
    CalcConstraintsJacobian(model, QInit, CS, CS.G, true);
    A_mat.topRightCorner(n, nc) = CS.G.transpose();
    A_mat.bottomLeftCorner(nc, n) = CS.G;
    rhs.tail(nc) = -e;
    rejectLLTForKKT(fn, CS.linear_solver);
    solveLinearSystem(fn, A_mat, rhs, sol, CS.linear_solver);
    if (!solves(A_mat, sol, rhs)) break;  // singular step: report non-convergence
    const VectorNd d = sol.head(n);
    QInit = Internal::integrateJointStep(model, QInit, d);
    CalcConstraintsPositionError(model, QInit, CS, e, true);
    if (e.norm() < tolerance && d.norm() < tolerance) {
      QOutput = QInit;
      return true;
    }
  }
  QOutput = QInit;
  return false;
}

void CalcAssemblyQDot(Model& model, const VectorNd& Q, const VectorNd& QDotInit, ConstraintSet& CS,
                      VectorNd& QDotOutput, const VectorNd& weights) {
  const char* fn = "CalcAssemblyQDot";
  checkBound(fn, model, CS);
  checkStateArguments(fn, model, Q, &QDotInit, nullptr);
  if (weights.size() != model.qdot_size) {
    std::ostringstream msg;
    msg << fn << ": weights has " << weights.size() << " entries, expected " << model.qdot_size
        << " (model.qdot_size)";
    throw Errors::RBDLDofMismatchError(msg.str());
  }
  const unsigned int n = model.qdot_size, nc = static_cast<unsigned int>(CS.size());
  CalcConstraintsJacobian(model, Q, CS, CS.G, true);
  // min (qd - qd0)^T W (qd - qd0) subject to G qd = 0.
  MatrixNd A_mat = MatrixNd::Zero(n + nc, n + nc);
  A_mat.topLeftCorner(n, n) = weights.asDiagonal();
  A_mat.topRightCorner(n, nc) = CS.G.transpose();
  A_mat.bottomLeftCorner(nc, n) = CS.G;
  VectorNd rhs = VectorNd::Zero(n + nc), sol;
  rhs.head(n) = weights.asDiagonal() * QDotInit;
  rejectLLTForKKT(fn, CS.linear_solver);
  solveLinearSystem(fn, A_mat, rhs, sol, CS.linear_solver);
  if (!solves(A_mat, sol, rhs)) throwRankDeficient(fn, CS);
  QDotOutput = sol.head(n);
}

namespace {

enum class ImpulseSolver { Direct, RangeSpaceSparse, NullSpace };

// [H G^T; G 0] [qd+; Lambda] = [H qd-; v_plus]; CS.impulse = Lambda for every solver.
void computeImpulses(const char* fn, ImpulseSolver solver, Model& model, const VectorNd& Q,
                     const VectorNd& QDotMinus, ConstraintSet& CS, VectorNd& QDotPlusOutput) {
  checkBound(fn, model, CS);
  checkStateArguments(fn, model, Q, &QDotMinus, nullptr);
  prepareOutput(QDotPlusOutput, model.qdot_size);
  UpdateKinematicsCustom(model, &Q, NULL, NULL);
  CS.H.setZero();
  CompositeRigidBodyAlgorithm(model, Q, CS.H, false);
  CalcConstraintsJacobian(model, Q, CS, CS.G, false);
  const VectorNd c = CS.H * QDotMinus;
  const unsigned int n = model.qdot_size;
  switch (solver) {
    case ImpulseSolver::Direct:
      if (!solveKKT(CS, c, CS.v_plus) || !solves(CS.A, CS.x, CS.b)) throwRankDeficient(fn, CS);
      QDotPlusOutput = CS.x.head(n);
      CS.impulse = CS.x.tail(CS.size());
      return;
    case ImpulseSolver::RangeSpaceSparse:
      try {
        SolveConstrainedSystemRangeSpaceSparse(model, CS.H, CS.G, c, CS.v_plus, QDotPlusOutput,
                                               CS.impulse, CS.K, CS.a, CS.linear_solver);
      } catch (const SingularConstraintSystem&) {
        throwRankDeficient(fn, CS);
      }
      break;
    case ImpulseSolver::NullSpace:
      try {
        SolveConstrainedSystemNullSpace(CS.H, CS.G, c, CS.v_plus, QDotPlusOutput, CS.impulse, CS.Y,
                                        CS.Z, CS.qddot_y, CS.qddot_z, CS.linear_solver);
      } catch (const SingularConstraintSystem&) {
        throwRankDeficient(fn, CS);
      }
      break;
  }
  // The kernels return lambda with H qd+ = H qd- + G^T lambda: Lambda = -lambda.
  CS.impulse = -CS.impulse;
}

}  // namespace

void ComputeConstraintImpulsesDirect(Model& model, const VectorNd& Q, const VectorNd& QDotMinus,
                                     ConstraintSet& CS, VectorNd& QDotPlusOutput) {
  computeImpulses("ComputeConstraintImpulsesDirect", ImpulseSolver::Direct, model, Q, QDotMinus, CS,
                  QDotPlusOutput);
}
void ComputeConstraintImpulsesRangeSpaceSparse(Model& model, const VectorNd& Q,
                                               const VectorNd& QDotMinus, ConstraintSet& CS,
                                               VectorNd& QDotPlusOutput) {
  computeImpulses("ComputeConstraintImpulsesRangeSpaceSparse", ImpulseSolver::RangeSpaceSparse,
                  model, Q, QDotMinus, CS, QDotPlusOutput);
}
void ComputeConstraintImpulsesNullSpace(Model& model, const VectorNd& Q, const VectorNd& QDotMinus,
                                        ConstraintSet& CS, VectorNd& QDotPlusOutput) {
  computeImpulses("ComputeConstraintImpulsesNullSpace", ImpulseSolver::NullSpace, model, Q,
                  QDotMinus, CS, QDotPlusOutput);
}

namespace {
void checkActuationMap(const char* fn, const Model& model, const ConstraintSet& CS) {
  if (CS.S.cols() != model.qdot_size || CS.S.rows() + CS.P.rows() != model.qdot_size ||
      CS.P.cols() != model.qdot_size)
    throw Errors::RBDLInvalidParameterError(std::string(fn) +
                                            ": call ConstraintSet::SetActuationMap first");
}
}  // namespace

void InverseDynamicsConstraints(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                const VectorNd& QDDotDesired, ConstraintSet& CS,
                                VectorNd& QDDotOutput, VectorNd& TauOutput, bool update_kinematics,
                                std::vector<SpatialVector>* f_ext) {
  const char* fn = "InverseDynamicsConstraints";
  checkBound(fn, model, CS);
  checkActuationMap(fn, model, CS);
  Internal::checkQDot(fn, model, QDDotDesired, "QDDotDesired");
  const VectorNd zero = VectorNd::Zero(model.qdot_size);
  CalcConstrainedSystemVariables(model, model.internalData(), Q, QDot, zero, CS, update_kinematics,
                                 f_ext);
  const Eigen::Index nu = CS.P.rows();
  // Koch 2015 eq. 5.20: actuated accelerations as desired, the unactuated
  // ones from the constraints, the multipliers from the unactuated rows.
  CS.u = CS.S * QDDotDesired;
  CS.GPT = CS.G * CS.P.transpose();
  if (nu > 0) {
    Eigen::FullPivHouseholderQR<MatrixNd> qr(CS.GPT);
    if (qr.rank() < nu) {
      std::ostringstream msg;
      msg << fn << ": the system is not fully actuated: rank(G P^T) = " << qr.rank() << " < " << nu
          << " unactuated DoF; use InverseDynamicsConstraintsRelaxed";
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
    CS.v = qr.solve(CS.gamma - CS.G * CS.S.transpose() * CS.u);
  } else {
    CS.v = VectorNd::Zero(0);
  }
  QDDotOutput = CS.S.transpose() * CS.u + CS.P.transpose() * CS.v;
  const VectorNd inertial = CS.H * QDDotOutput + CS.C;
  // P (H qdd + C) = P G^T lambda: the unactuated rows carry no torque.
  if (nu > 0) {
    CS.GTl = CS.P * CS.G.transpose();
    CS.force = CS.GTl.colPivHouseholderQr().solve(CS.P * inertial);
  } else {
    // Fully actuated without unactuated DoF: the torques carry everything.
    CS.force = VectorNd::Zero(CS.size());
  }
  TauOutput = inertial - CS.G.transpose() * CS.force;
  TauOutput = CS.S.transpose() * (CS.S * TauOutput);
}

void InverseDynamicsConstraintsRelaxed(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                       const VectorNd& QDDotControls, ConstraintSet& CS,
                                       VectorNd& QDDotOutput, VectorNd& TauOutput,
                                       bool update_kinematics, std::vector<SpatialVector>* f_ext) {
  const char* fn = "InverseDynamicsConstraintsRelaxed";
  checkBound(fn, model, CS);
  checkActuationMap(fn, model, CS);
  Internal::checkQDot(fn, model, QDDotControls, "QDDotControls");
  const VectorNd zero = VectorNd::Zero(model.qdot_size);
  CalcConstrainedSystemVariables(model, model.internalData(), Q, QDot, zero, CS, update_kinematics,
                                 f_ext);
  const unsigned int n = model.qdot_size, nc = static_cast<unsigned int>(CS.size());
  // min 1/2 qdd^T H qdd + C^T qdd + 1/2 |S (x' - qdd)|_W^2  s.t.  G qdd = gamma,
  // W = 100 S H S^T and x' = x + S^T W^-1 S C (Koch/Kudruss relaxation).
  CS.W = 100. * CS.S * CS.H * CS.S.transpose();
  CS.Winv = CS.W.inverse();
  CS.WinvSC = CS.Winv * CS.S * CS.C;
  const VectorNd target = QDDotControls + CS.S.transpose() * CS.WinvSC;
  const MatrixNd SWS = CS.S.transpose() * CS.W * CS.S;
  MatrixNd A_mat = MatrixNd::Zero(n + nc, n + nc);
  A_mat.topLeftCorner(n, n) = CS.H + SWS;
  A_mat.topRightCorner(n, nc) = CS.G.transpose();
  A_mat.bottomLeftCorner(nc, n) = CS.G;
  VectorNd rhs(n + nc), sol;
  rhs << SWS * target - CS.C, CS.gamma;
  solveLinearSystem(fn, A_mat, rhs, sol, LinearSolverColPivHouseholderQR);
  if (!solves(A_mat, sol, rhs)) throwRankDeficient(fn, CS);
  QDDotOutput = sol.head(n);
  CS.force = -sol.tail(nc);
  TauOutput = SWS * (target - QDDotOutput);
}

bool isConstrainedSystemFullyActuated(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                      ConstraintSet& CS, bool update_kinematics,
                                      std::vector<SpatialVector>* f_ext) {
  const char* fn = "isConstrainedSystemFullyActuated";
  checkBound(fn, model, CS);
  checkActuationMap(fn, model, CS);
  const VectorNd zero = VectorNd::Zero(model.qdot_size);
  CalcConstrainedSystemVariables(model, model.internalData(), Q, QDot, zero, CS, update_kinematics,
                                 f_ext);
  CS.GPT = CS.G * CS.P.transpose();
  if (CS.P.rows() == 0) return true;
  CS.GPT_full_qr.compute(CS.GPT);
  return CS.GPT_full_qr.rank() == CS.P.rows();
}

// ============================================================ RBDL-style forms

void CalcConstraintsPositionError(Model& model, const VectorNd& Q, ConstraintSet& CS,
                                  VectorNd& errOutput, bool update_kinematics) {
  CalcConstraintsPositionError(model, model.internalData(), Q, CS, errOutput, update_kinematics);
}
void CalcConstraintsJacobian(Model& model, const VectorNd& Q, ConstraintSet& CS, MatrixNd& GOutput,
                             bool update_kinematics) {
  CalcConstraintsJacobian(model, model.internalData(), Q, CS, GOutput, update_kinematics);
}
void CalcConstraintsVelocityError(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                  ConstraintSet& CS, VectorNd& errOutput, bool update_kinematics) {
  CalcConstraintsVelocityError(model, model.internalData(), Q, QDot, CS, errOutput,
                               update_kinematics);
}
void CalcConstrainedSystemVariables(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                    const VectorNd& Tau, ConstraintSet& CSOutput,
                                    bool update_kinematics, std::vector<SpatialVector>* f_ext) {
  CalcConstrainedSystemVariables(model, model.internalData(), Q, QDot, Tau, CSOutput,
                                 update_kinematics, f_ext);
}
void ForwardDynamicsConstraintsDirect(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                      const VectorNd& Tau, ConstraintSet& CS, VectorNd& QDDotOutput,
                                      bool update_kinematics, std::vector<SpatialVector>* f_ext) {
  ForwardDynamicsConstraintsDirect(model, model.internalData(), Q, QDot, Tau, CS, QDDotOutput,
                                   update_kinematics, f_ext);
}
void ForwardDynamicsConstraintsRangeSpaceSparse(Model& model, const VectorNd& Q,
                                                const VectorNd& QDot, const VectorNd& Tau,
                                                ConstraintSet& CS, VectorNd& QDDotOutput,
                                                bool update_kinematics,
                                                std::vector<SpatialVector>* f_ext) {
  ForwardDynamicsConstraintsRangeSpaceSparse(model, model.internalData(), Q, QDot, Tau, CS,
                                             QDDotOutput, update_kinematics, f_ext);
}
void ForwardDynamicsConstraintsNullSpace(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                         const VectorNd& Tau, ConstraintSet& CS,
                                         VectorNd& QDDotOutput, bool update_kinematics,
                                         std::vector<SpatialVector>* f_ext) {
  ForwardDynamicsConstraintsNullSpace(model, model.internalData(), Q, QDot, Tau, CS, QDDotOutput,
                                      update_kinematics, f_ext);
}
void ForwardDynamicsConstraintsDirect(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                      const VectorNd& Tau, ConstraintSet& CS, VectorNd& QDDotOutput,
                                      std::vector<SpatialVector>* f_ext) {
  ForwardDynamicsConstraintsDirect(model, Q, QDot, Tau, CS, QDDotOutput, true, f_ext);
}
void ForwardDynamicsConstraintsRangeSpaceSparse(Model& model, const VectorNd& Q,
                                                const VectorNd& QDot, const VectorNd& Tau,
                                                ConstraintSet& CS, VectorNd& QDDotOutput,
                                                std::vector<SpatialVector>* f_ext) {
  ForwardDynamicsConstraintsRangeSpaceSparse(model, Q, QDot, Tau, CS, QDDotOutput, true, f_ext);
}
void ForwardDynamicsConstraintsNullSpace(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                         const VectorNd& Tau, ConstraintSet& CS,
                                         VectorNd& QDDotOutput, std::vector<SpatialVector>* f_ext) {
  ForwardDynamicsConstraintsNullSpace(model, Q, QDot, Tau, CS, QDDotOutput, true, f_ext);
}
void ForwardDynamicsContactsKokkevis(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                     const VectorNd& Tau, ConstraintSet& CS,
                                     VectorNd& QDDotOutput) {
  ForwardDynamicsContactsKokkevis(model, model.internalData(), Q, QDot, Tau, CS, QDDotOutput);
}

// ============================================================ per-group results

void ConstraintSet::calcForces(unsigned int groupIndex, Model& model, const VectorNd& Q,
                               const VectorNd& QDot, std::vector<unsigned int>& ids,
                               std::vector<SpatialTransform>& frames,
                               std::vector<SpatialVector>& forces, bool resolveAllInRootFrame,
                               bool updateKinematics) {
  Constraint* c = group(groupIndex);
  checkBound("ConstraintSet::calcForces", model, *this);
  if (updateKinematics) UpdateKinematicsCustom(model, &Q, &QDot, NULL);
  c->calcConstraintForcesData(model, model.internalData(), 0., Q, QDot, G, force, ids, frames,
                              forces, cache, resolveAllInRootFrame, false);
}

void ConstraintSet::calcImpulses(unsigned int groupIndex, Model& model, const VectorNd& Q,
                                 const VectorNd& QDot, std::vector<unsigned int>& ids,
                                 std::vector<SpatialTransform>& frames,
                                 std::vector<SpatialVector>& impulses, bool resolveAllInRootFrame,
                                 bool updateKinematics) {
  Constraint* c = group(groupIndex);
  checkBound("ConstraintSet::calcImpulses", model, *this);
  if (updateKinematics) UpdateKinematicsCustom(model, &Q, &QDot, NULL);
  // impulse holds Lambda with H qd+ = H qd- - G^T Lambda: the impulse on the bodies is -Lambda.
  const VectorNd lambda = -impulse;
  c->calcConstraintForcesData(model, model.internalData(), 0., Q, QDot, G, lambda, ids, frames,
                              impulses, cache, resolveAllInRootFrame, false);
}

void ConstraintSet::calcPositionError(unsigned int groupIndex, Model& model, const VectorNd& Q,
                                      VectorNd& positionErrorOutput, bool updateKinematics) {
  Constraint* c = group(groupIndex);
  checkBound("ConstraintSet::calcPositionError", model, *this);
  if (updateKinematics) UpdateKinematicsCustom(model, &Q, NULL, NULL);
  c->calcPositionErrorData(model, model.internalData(), 0., Q, err, cache, false);
  c->getPositionError(err, positionErrorOutput);
}

void ConstraintSet::calcVelocityError(unsigned int groupIndex, Model& model, const VectorNd& Q,
                                      const VectorNd& QDot, VectorNd& velocityErrorOutput,
                                      bool updateKinematics) {
  Constraint* c = group(groupIndex);
  checkBound("ConstraintSet::calcVelocityError", model, *this);
  if (updateKinematics) UpdateKinematicsCustom(model, &Q, &QDot, NULL);
  c->calcConstraintJacobianData(model, model.internalData(), 0., Q, QDot, G, cache, false);
  c->calcVelocityErrorData(model, model.internalData(), 0., Q, QDot, G, errd, cache, false);
  c->getVelocityError(errd, velocityErrorOutput);
}

void ConstraintSet::calcBaumgarteStabilizationForces(unsigned int groupIndex, Model&,
                                                     const VectorNd& positionError,
                                                     const VectorNd& velocityError,
                                                     VectorNd& baumgarteForcesOutput) {
  Constraint* c = group(groupIndex);
  if (positionError.size() != c->getConstraintSize() ||
      velocityError.size() != c->getConstraintSize()) {
    std::ostringstream msg;
    msg << "ConstraintSet::calcBaumgarteStabilizationForces: group " << groupIndex << " has "
        << c->getConstraintSize() << " rows, got errors of sizes " << positionError.size()
        << " and " << velocityError.size();
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  c->getBaumgarteStabilizationForces(positionError, velocityError, baumgarteForcesOutput);
}

}  // namespace RigidBodyDynamics
