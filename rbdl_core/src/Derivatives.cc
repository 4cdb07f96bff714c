// Analytic derivatives of RNEA and forward dynamics (see rbdl/Derivatives.h).
//
// Everything is expressed in base coordinates ("world"), where a change of q_j
// moves the subtree of joint j by the screw S_j: a quantity attached to a body
// k in that subtree changes as dS_k = S_j x S_k, dI_k = S_j x* I_k - I_k S_j x.
// With the RNEA of Featherstone Table 5.1 in world form,
//   v_k = v_lambda + S_k qdot_k,  a_k = a_lambda + S_k qddot_k + v_k x S_k qdot_k
//   (a_0 = -gravity),  f_k = I_k a_k + v_k x* I_k v_k,  F_k = sum of f over the
//   subtree of k,  tau_k = S_k^T F_k,
// differentiating gives, for a body k in the subtree of the body b of DoF j,
// with lambda the parent of b:
//   d v_k / d q_j    = S_j x v_k - w_j,          w_j = S_j x v_lambda,
//   d a_k / d q_j    = S_j x a_k + v_k x w_j + c_j,  c_j = -S_j x a_lambda + w_j x v_lambda,
//   d f_k / d q_j    = S_j x* f_k - M_k w_j + I_k c_j,
//   d f_k / d qdot_j = M_k S_j + I_k psi_j,      psi_j = (v_lambda + v_b) x S_j,
// with M_k s = v_k x* I_k s - I_k (v_k x s) + s x* (I_k v_k). Summed over a
// subtree these use only composites Ic and Mc. For a row DoF i of body b_i:
//   b_j ancestor of or equal to b_i:  dtau_i/dq_j    = -alpha_i . w_j + beta_i . c_j
//                                     dtau_i/dqdot_j =  alpha_i . S_j + beta_i . psi_j
//       (alpha_i = Mc^T S_i, beta_i = Ic S_i of b_i; the terms dS_i^T F_i and
//        S_i^T (S_j x* F_i) cancel),
//       (with f_ext, constant in base coordinates, the cancellation leaves
//        + epsilon_i . S_j in dtau_i/dq_j, epsilon_i = -S_i x* F_ext of b_i's subtree),
//   b_i a strict ancestor of b_j:     dtau_i/dq_j    = S_i . zeta_j,
//                                     zeta_j  = S_j x* F_b - Mc_b w_j + Ic_b c_j,
//                                     dtau_i/dqdot_j = S_i . gamma_j,
//                                     gamma_j = Mc_b S_j + Ic_b psi_j.
// The pair loops touch only DoFs on one path and cost 12 multiply-adds each.
#include "rbdl/Derivatives.h"

#include <algorithm>
#include <string>

#include "rbdl/Dynamics.h"
#include "rbdl/rbdl_errors.h"
#include "rbdl/rbdl_mathutils.h"
#include "instruction_set_dispatch.h"
#include "rbdl/tpl/DynamicsTpl.h"

namespace RigidBodyDynamics {

using namespace Math;

namespace {

bool hasConstantMotionSubspace(const Joint& joint) {
  switch (joint.mJointType) {
    case JointTypeEulerZYX:
    case JointTypeEulerXYZ:
    case JointTypeEulerYXZ:
    case JointTypeEulerZXY:
    case JointTypeCustom:
      return false;
    case JointTypeHelical: {
      // RBDL turns the translation axis with the child frame: constant only
      // when it is parallel to the rotation axis (a screw) or zero.
      const Vector3d rotation = joint.mJointAxes[0].head<3>();
      const Vector3d translation = joint.mJointAxes[0].tail<3>();
      return rotation.cross(translation).norm() <= 1e-12 * translation.norm();
    }
    default:
      return true;
  }
}

void checkSupportedJoints(const char* function, const Model& model) {
  for (unsigned int i = 1; i < model.mBodies.size(); ++i) {
    if (hasConstantMotionSubspace(model.mJoints[i])) continue;
    std::string name = model.GetBodyName(i);
    throw Errors::RBDLMissingImplementationError(
        std::string(function) + ": body " + std::to_string(i) +
        (name.empty() ? std::string() : " ('" + name + "')") + " has a " +
        JointMap[model.mJoints[i].mJointType].name +
        " joint whose motion subspace depends on q; analytic derivatives need joints with a "
        "constant motion subspace (use the automatic-differentiation forms of "
        "rbdl/tpl/DynamicsTpl.h instead)");
  }
}

void resizeIfNeeded(MatrixNd& m, Eigen::Index n) {
  if (m.rows() != n || m.cols() != n) m.resize(n, n);
}

/// Sizes the per-body and per-DoF work arrays (O(n) memory) on the first
/// derivative call on `data`; Data::resize() empties them, so matching sizes
/// mean they belong to `model`. H and dtau_dqdot (n x n) are left to
/// ForwardDynamicsDerivatives, the only user.
void sizeDerivativeWork(const Model& model, Data& data) {
  Data::DerivativeWork& w = data.derivative_work;
  const size_t bodies = model.mBodies.size();
  const Eigen::Index n = model.qdot_size;
  if (w.v.size() == bodies && w.S.cols() == n) return;
  for (auto* per_body : {&w.v, &w.a, &w.F, &w.F_ext})
    per_body->assign(bodies, SpatialVector::Zero());
  w.Ic.assign(bodies, SpatialRigidBodyInertia());
  w.Tc.assign(bodies, Matrix3d::Zero());
  w.pc.assign(bodies, Vector3d::Zero());
  for (auto* columns : {&w.S, &w.w, &w.c, &w.psi, &w.alpha, &w.beta, &w.zeta, &w.gamma, &w.epsilon})
    columns->setZero(6, n);
  w.rhs.setZero(n);
}

/// World-form quantities of one body after the RNEA forward pass: v, a, the
/// inertial force f (without f_ext), the world inertia I = [A hx; -hx m1] and M.
/// With I v = [n; p], M = crf(v) I - I crm(v) + [-nx -px; -px 0] reduces to
/// [T 0; -2 px 0] with T = wx A - A wx - (h v^T + v h^T) + 2 (v.h) 1 - nx
/// (the top-right block is [w x h + m v - p]x = 0).
void worldQuantities(const Model& model, Data& data, unsigned int i,
                     const SpatialTransform& to_world, const std::vector<SpatialVector>* f_ext) {
  Data::DerivativeWork& w = data.derivative_work;
  w.v[i] = to_world.apply(data.v[i]);
  w.a[i] = to_world.apply(data.a[i]);
  // data.f = I a + v x* I v - X* f_ext (body coordinates); X^T X* = 1.
  w.F[i] = data.X_base[i].applyTranspose(data.f[i]);
  w.F_ext[i] = f_ext ? (*f_ext)[i] : SpatialVector::Zero();
  w.F[i] += w.F_ext[i];
  const SpatialRigidBodyInertia& I = w.Ic[i] = data.X_base[i].applyTranspose(model.I[i]);
  const Vector3d omega = w.v[i].head<3>(), vel = w.v[i].tail<3>();
  const SpatialVector momentum = I * w.v[i];
  const Matrix3d A = I.inertia(), wx = VectorCrossMatrix(omega);
  Matrix3d& T = w.Tc[i];
  T.noalias() = wx * A;
  T.noalias() -= A * wx;
  T.noalias() -= I.h * vel.transpose() + vel * I.h.transpose();
  T.diagonal().array() += 2. * vel.dot(I.h);
  T -= VectorCrossMatrix(Vector3d(momentum.head<3>()));
  w.pc[i] = momentum.tail<3>();
}

/// Mc s and Mc^T s of the composite M = [Tc 0; -2 pc x 0].
SpatialVector applyM(const Data::DerivativeWork& w, unsigned int b, const SpatialVector& s) {
  SpatialVector out;
  out.head<3>() = w.Tc[b] * s.head<3>();
  out.tail<3>() = -2. * w.pc[b].cross(Vector3d(s.head<3>()));
  return out;
}
SpatialVector applyMTranspose(const Data::DerivativeWork& w, unsigned int b,
                              const SpatialVector& s) {
  SpatialVector out;
  out.head<3>() = w.Tc[b].transpose() * s.head<3>() + 2. * w.pc[b].cross(Vector3d(s.tail<3>()));
  out.tail<3>().setZero();
  return out;
}

/// The motion subspace columns of body i's joint in world coordinates.
void worldMotionSubspace(const Model& model, Data& data, unsigned int i,
                         const SpatialTransform& to_world) {
  const Joint& joint = model.mJoints[i];
  const unsigned int qi = joint.q_index;
  if (joint.mDoFCount == 1) {
    data.derivative_work.S.col(qi) = to_world.apply(data.S[i]);
  } else {
    for (unsigned int k = 0; k < joint.mDoFCount; ++k)
      data.derivative_work.S.col(qi + k) =
          to_world.apply(SpatialVector(data.multdof3_S[i].col(static_cast<Eigen::Index>(k))));
  }
}

/// The derivative matrices from the world quantities of the RNEA at (Q, QDot, QDDot).
void assembleDerivatives(const Model& model, Data& data, MatrixNd& dtau_dq, MatrixNd& dtau_dqdot) {
  Data::DerivativeWork& w = data.derivative_work;
  const unsigned int bodies = static_cast<unsigned int>(model.mBodies.size());
  // Composites (backward pass, Featherstone Table 6.2 order).
  for (unsigned int i = bodies - 1; i > 0; --i) {
    const unsigned int parent = model.lambda[i];
    if (parent == 0) continue;
    w.F[parent] += w.F[i];
    w.F_ext[parent] += w.F_ext[i];
    w.Ic[parent] += w.Ic[i];
    w.Tc[parent] += w.Tc[i];
    w.pc[parent] += w.pc[i];
  }
  // Per-DoF vectors.
  for (unsigned int b = 1; b < bodies; ++b) {
    const unsigned int parent = model.lambda[b];
    const SpatialVector v_parent = parent == 0 ? SpatialVector::Zero() : w.v[parent];
    const SpatialVector a_parent = parent == 0 ? w.a[0] : w.a[parent];
    const unsigned int qi = model.mJoints[b].q_index;
    for (unsigned int k = 0; k < model.mJoints[b].mDoFCount; ++k) {
      const unsigned int j = qi + k;
      const SpatialVector S = w.S.col(j);
      const SpatialVector wj = crossm(S, v_parent);
      const SpatialVector cj = crossm(wj, v_parent) - crossm(S, a_parent);
      const SpatialVector psi = crossm(SpatialVector(v_parent + w.v[b]), S);
      w.w.col(j) = wj;
      w.c.col(j) = cj;
      w.psi.col(j) = psi;
      w.alpha.col(j) = applyMTranspose(w, b, S);
      w.beta.col(j) = w.Ic[b] * S;
      w.zeta.col(j) = crossf(S, w.F[b]) - applyM(w, b, wj) + w.Ic[b] * cj;
      w.gamma.col(j) = applyM(w, b, S) + w.Ic[b] * psi;
      w.epsilon.col(j) = -crossf(S, w.F_ext[b]);
    }
  }
  // Pairs on one path: walk from each body up to the root.
  typedef Eigen::Map<const Eigen::Matrix<double, 6, 1> > Column;
  const auto column = [](const Eigen::Matrix<double, 6, Eigen::Dynamic>& m, unsigned int j) {
    return Column(m.data() + 6 * static_cast<Eigen::Index>(j));
  };
  for (unsigned int bi = 1; bi < bodies; ++bi) {
    const Joint& joint_i = model.mJoints[bi];
    for (unsigned int ki = 0; ki < joint_i.mDoFCount; ++ki) {
      const unsigned int i = joint_i.q_index + ki;
      const Eigen::Matrix<double, 6, 1> alpha = column(w.alpha, i), beta = column(w.beta, i),
                                        epsilon = column(w.epsilon, i), zeta = column(w.zeta, i),
                                        gamma = column(w.gamma, i);
      for (unsigned int bj = bi; bj != 0; bj = model.lambda[bj]) {
        const Joint& joint_j = model.mJoints[bj];
        for (unsigned int kj = 0; kj < joint_j.mDoFCount; ++kj) {
          const unsigned int j = joint_j.q_index + kj;
          const Column S_j = column(w.S, j);
          dtau_dq(i, j) = beta.dot(column(w.c, j)) - alpha.dot(column(w.w, j)) + epsilon.dot(S_j);
          dtau_dqdot(i, j) = alpha.dot(S_j) + beta.dot(column(w.psi, j));
          if (bj == bi) continue;
          // j's body is a strict ancestor: the column of DoF i in row j.
          dtau_dq(j, i) = S_j.dot(zeta);
          dtau_dqdot(j, i) = S_j.dot(gamma);
        }
      }
    }
  }
}

/// H^-1 (dense, symmetric) from L^T of Internal::factorizeLTLTransposed.
/// Z = L^-1 L^-T satisfies L Z = L^-T, which is upper triangular with the
/// diagonal 1/L_jj; row j of that identity, below and on the diagonal, gives
///   Z_ji = -(1/L_jj) sum_m L_jm Z_mi  (i < j),
///   Z_jj = (1/L_jj) (1/L_jj - sum_m L_jm Z_mj),
/// with m over the ancestors of j, the only nonzeros of row j of L
/// (Featherstone section 6.5). Rows in increasing order need only finished
/// ones: O(n^2 d) for ancestor depth d, against O(n^3) for a dense inverse.
void inverseFromFactor(const Model& model, const MatrixNd& L_T, MatrixNd& Z) {
  const int n = static_cast<int>(model.qdot_size);
  double* const z = Z.data();
  for (int j = 0; j < n; ++j) {
    double* const z_j = z + static_cast<ptrdiff_t>(j) * n;                 // Z_ji = Z_ij, i < j
    const double* const L_j = L_T.data() + static_cast<ptrdiff_t>(j) * n;  // L_jm
    const int parent = Internal::parentDoF(model.lambda_q, j);
    std::fill(z_j, z_j + j, 0.);
    Internal::forEachRunToRoot(model.lambda_q, model.dof_chain_start, parent,
                               [&](int first, int last) {
                                 for (int m = first; m <= last; ++m) {
                                   const double* const z_m = z + static_cast<ptrdiff_t>(m) * n;
                                   const double L_jm = L_j[m];
                                   for (int i = 0; i < j; ++i)
                                     z_j[i] -= L_jm * z_m[i];
                                 }
                               });
    const double inverse_pivot = 1. / L_j[j];
    for (int i = 0; i < j; ++i) {
      z_j[i] *= inverse_pivot;
      z[j + static_cast<ptrdiff_t>(i) * n] = z_j[i];
    }
    double ancestor_sum = 0.;
    Internal::forEachRunToRoot(model.lambda_q, model.dof_chain_start, parent,
                               [&](int first, int last) {
                                 for (int m = first; m <= last; ++m)
                                   ancestor_sum += L_j[m] * z_j[m];
                               });
    z_j[j] = inverse_pivot * (inverse_pivot - ancestor_sum);
  }
}

/// P = -H^-1 D for an RNEA derivative D, column by column over D's nonzeros:
/// D_ij vanishes unless the bodies of DoFs i and j lie on one path to the
/// root (a third of the entries on a quadruped), and the columns of a
/// floating base's translation vanish without external forces.
void multiplyByNegatedInverse(const MatrixNd& H_inverse, const MatrixNd& D, MatrixNd& P) {
  const Eigen::Index n = D.rows();
  resizeIfNeeded(P, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double* const p_j = P.data() + j * n;
    const double* const d_j = D.data() + j * n;
    std::fill(p_j, p_j + n, 0.);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double D_ij = d_j[i];
      if (D_ij == 0.) continue;
      const double* const h_i = H_inverse.data() + i * n;
      for (Eigen::Index r = 0; r < n; ++r)
        p_j[r] -= D_ij * h_i[r];
    }
  }
}

void checkInputs(const char* fn, const Model& model, Data& data, const VectorNd& Q,
                 const VectorNd& QDot, const VectorNd& third, const char* third_name,
                 const std::vector<SpatialVector>* f_ext) {
  Internal::checkData(fn, model, data);
  Internal::checkGravity(fn, model);
  Internal::checkQ(fn, model, Q);
  Internal::checkQDot(fn, model, QDot, "QDot");
  Internal::checkQDot(fn, model, third, third_name);
  Internal::checkExternalForces(fn, model, f_ext);
  checkSupportedJoints(fn, model);
  sizeDerivativeWork(model, data);
}

/// kinematics_current: data holds the transforms, velocities and c of a
/// forward pass at Q and QDot (ForwardDynamicsDerivatives' NonlinearEffects).
void inverseDynamicsDerivatives(const Model& model, Data& data, const VectorNd& Q,
                                const VectorNd& QDot, const VectorNd& QDDot, MatrixNd& dtau_dq,
                                MatrixNd& dtau_dqdot, const std::vector<SpatialVector>* f_ext,
                                bool kinematics_current) {
  const Eigen::Index n = model.qdot_size;
  resizeIfNeeded(dtau_dq, n);
  resizeIfNeeded(dtau_dqdot, n);
  dtau_dq.setZero();
  dtau_dqdot.setZero();
  if (kinematics_current)
    Internal::rneaForwardPass<double, false>(model, data, Q, QDot, &QDDot, f_ext);
  else
    Internal::rneaForwardPass<double>(model, data, Q, QDot, &QDDot, f_ext);
  data.derivative_work.a[0] = data.a[0];  // -gravity, the same in every frame of the base
  for (unsigned int i = 1; i < model.mBodies.size(); ++i) {
    const SpatialTransform to_world = data.X_base[i].inverse();
    worldQuantities(model, data, i, to_world, f_ext);
    worldMotionSubspace(model, data, i, to_world);
  }
  assembleDerivatives(model, data, dtau_dq, dtau_dqdot);
}

void checkedInverseDynamicsDerivatives(const Model& model, Data& data, const VectorNd& Q,
                                       const VectorNd& QDot, const VectorNd& QDDot,
                                       MatrixNd& dtau_dq, MatrixNd& dtau_dqdot,
                                       const std::vector<SpatialVector>* f_ext) {
  checkInputs("InverseDynamicsDerivatives", model, data, Q, QDot, QDDot, "QDDot", f_ext);
  inverseDynamicsDerivatives(model, data, Q, QDot, QDDot, dtau_dq, dtau_dqdot, f_ext, false);
}

void checkedForwardDynamicsDerivatives(const Model& model, Data& data, const VectorNd& Q,
                                       const VectorNd& QDot, const VectorNd& Tau, VectorNd& QDDot,
                                       MatrixNd& dqddot_dq, MatrixNd& dqddot_dqdot,
                                       MatrixNd& dqddot_dtau,
                                       const std::vector<SpatialVector>* f_ext) {
  checkInputs("ForwardDynamicsDerivatives", model, data, Q, QDot, Tau, "Tau", f_ext);
  const Eigen::Index n = model.qdot_size;
  if (QDDot.size() != n) QDDot.resize(n);
  resizeIfNeeded(dqddot_dtau, n);
  // H qddot = tau - C(q, qdot) (Featherstone eq. 6.1), solved with the H^-1 the
  // derivatives need anyway: CRBA and C cost less than a separate ABA.
  Data::DerivativeWork& w = data.derivative_work;
  MatrixNd& H = w.H;
  resizeIfNeeded(H, n);
  Internal::nonlinearEffects<double>(model, data, Q, QDot, w.rhs, f_ext);
  w.rhs = Tau - w.rhs;
  H.setZero();
  Internal::compositeRigidBodyAlgorithm<double>(model, data, Q, H, false);
  Internal::factorizeLTLTransposed("ForwardDynamicsDerivatives", model, H);
  inverseFromFactor(model, H, dqddot_dtau);
  QDDot.noalias() = dqddot_dtau * w.rhs;
  // d qddot = H^-1 (d tau - dRNEA|qddot).
  inverseDynamicsDerivatives(model, data, Q, QDot, QDDot, H, w.dtau_dqdot, f_ext, true);
  multiplyByNegatedInverse(dqddot_dtau, H, dqddot_dq);
  multiplyByNegatedInverse(dqddot_dtau, w.dtau_dqdot, dqddot_dqdot);
}

}  // namespace

void InverseDynamicsDerivatives(const Model& model, Data& data, const VectorNd& Q,
                                const VectorNd& QDot, const VectorNd& QDDot, MatrixNd& dtau_dq,
                                MatrixNd& dtau_dqdot, const std::vector<SpatialVector>* f_ext) {
  Internal::dispatch<&checkedInverseDynamicsDerivatives>(model, data, Q, QDot, QDDot, dtau_dq,
                                                         dtau_dqdot, f_ext);
}

void InverseDynamicsDerivatives(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                const VectorNd& QDDot, MatrixNd& dtau_dq, MatrixNd& dtau_dqdot,
                                const std::vector<SpatialVector>* f_ext) {
  InverseDynamicsDerivatives(model, model.internalData(), Q, QDot, QDDot, dtau_dq, dtau_dqdot,
                             f_ext);
}

void ForwardDynamicsDerivatives(const Model& model, Data& data, const VectorNd& Q,
                                const VectorNd& QDot, const VectorNd& Tau, VectorNd& QDDot,
                                MatrixNd& dqddot_dq, MatrixNd& dqddot_dqdot, MatrixNd& dqddot_dtau,
                                const std::vector<SpatialVector>* f_ext) {
  Internal::dispatch<&checkedForwardDynamicsDerivatives>(
      model, data, Q, QDot, Tau, QDDot, dqddot_dq, dqddot_dqdot, dqddot_dtau, f_ext);
}

void ForwardDynamicsDerivatives(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                const VectorNd& Tau, VectorNd& QDDot, MatrixNd& dqddot_dq,
                                MatrixNd& dqddot_dqdot, MatrixNd& dqddot_dtau,
                                const std::vector<SpatialVector>* f_ext) {
  ForwardDynamicsDerivatives(model, model.internalData(), Q, QDot, Tau, QDDot, dqddot_dq,
                             dqddot_dqdot, dqddot_dtau, f_ext);
}

namespace {

// Point kinematics in base coordinates: p moves with body k, v_k = [w; v_O] and
// a_k = [alpha; a_O] are its spatial velocity and acceleration (a_0 = 0), so
//   v_p = v_O + w x p,   a_p = a_O + alpha x p + w x v_p   (Featherstone eq. 2.38).
// For DoF j of an ancestor (or k's own) joint, with body b and parent lambda,
// the identities of the header comment give
//   dp/dq_j = S_j at p,  dv_k/dq_j = S_j x v_k - w_j,
//   da_k/dq_j = S_j x a_k + v_k x w_j + c_j,
//   dv_k/dqdot_j = S_j,  da_k/dqdot_j = v_b x S_j + S_j x (v_k - v_lambda),
// and the chain rule through the two point formulas does the rest. The angular
// rows (w, alpha) are those of v_k and a_k themselves.
void pointAccelerationDerivatives(const char* fn, const Model& model, Data& data, const VectorNd& Q,
                                  const VectorNd& QDot, const VectorNd& QDDot, unsigned int body_id,
                                  const Vector3d& point_position, MatrixNd& dv_dq, MatrixNd& da_dq,
                                  MatrixNd& da_dqdot, bool update_kinematics) {
  checkInputs(fn, model, data, Q, QDot, QDDot, "QDDot", nullptr);
  Internal::checkBodyId(fn, model, body_id);
  Internal::checkFinite(fn, "point_position", point_position);
  const Eigen::Index n = model.qdot_size;
  for (MatrixNd* m : {&dv_dq, &da_dq, &da_dqdot}) {
    if (m->rows() != 6 || m->cols() != n) m->resize(6, n);
    m->setZero();
  }
  if (update_kinematics) UpdateKinematicsCustom<double>(model, data, &Q, &QDot, &QDDot);
  const unsigned int k = Internal::movableBodyOf(model, body_id);
  const Vector3d p =
      CalcBodyToBaseCoordinates<double>(model, data, Q, body_id, point_position, false);
  const auto world = [&data](unsigned int i, const SpatialVector& body_vector) {
    return i == 0 ? SpatialVector(SpatialVector::Zero())
                  : SpatialVector(data.X_base[i].inverse().apply(body_vector));
  };
  const auto at_point = [&p](const SpatialVector& m) -> Vector3d {
    return m.tail<3>() + m.head<3>().cross(p);
  };
  const SpatialVector v_k = world(k, data.v[k]), a_k = world(k, data.a[k]);
  const Vector3d omega = v_k.head<3>(), alpha = a_k.head<3>(), v_p = at_point(v_k);
  for (unsigned int b = k; b != 0; b = model.lambda[b]) {
    const unsigned int parent = model.lambda[b];
    const SpatialTransform to_world = data.X_base[b].inverse();
    worldMotionSubspace(model, data, b, to_world);
    const SpatialVector v_b = to_world.apply(data.v[b]);
    const SpatialVector v_parent = world(parent, data.v[parent]),
                        a_parent = world(parent, data.a[parent]);
    for (unsigned int d = 0; d < model.mJoints[b].mDoFCount; ++d) {
      const unsigned int j = model.mJoints[b].q_index + d;
      const SpatialVector S = data.derivative_work.S.col(j);
      const SpatialVector w_j = crossm(S, v_parent);
      const SpatialVector c_j = crossm(w_j, v_parent) - crossm(S, a_parent);
      const Vector3d dp = at_point(S);
      const SpatialVector dv = crossm(S, v_k) - w_j;
      const SpatialVector da = crossm(S, a_k) + crossm(v_k, w_j) + c_j;
      const Vector3d dv_p = at_point(dv) + omega.cross(dp);
      dv_dq.col(j) << dv.head<3>(), dv_p;
      da_dq.col(j) << da.head<3>(),
          at_point(da) + alpha.cross(dp) + dv.head<3>().cross(v_p) + omega.cross(dv_p);
      const SpatialVector da_rate = crossm(v_b, S) + crossm(S, SpatialVector(v_k - v_parent));
      da_dqdot.col(j) << da_rate.head<3>(),
          at_point(da_rate) + S.head<3>().cross(v_p) + omega.cross(dp);
    }
  }
}

}  // namespace

void CalcPointAcceleration6DDerivatives(const Model& model, Data& data, const VectorNd& Q,
                                        const VectorNd& QDot, const VectorNd& QDDot,
                                        unsigned int body_id, const Vector3d& point_position,
                                        MatrixNd& dv_dq, MatrixNd& da_dq, MatrixNd& da_dqdot,
                                        bool update_kinematics) {
  pointAccelerationDerivatives("CalcPointAcceleration6DDerivatives", model, data, Q, QDot, QDDot,
                               body_id, point_position, dv_dq, da_dq, da_dqdot, update_kinematics);
}

void CalcPointAccelerationDerivatives(const Model& model, Data& data, const VectorNd& Q,
                                      const VectorNd& QDot, const VectorNd& QDDot,
                                      unsigned int body_id, const Vector3d& point_position,
                                      MatrixNd& dv_dq, MatrixNd& da_dq, MatrixNd& da_dqdot,
                                      bool update_kinematics) {
  MatrixNd dv6, da6, da6_rate;
  pointAccelerationDerivatives("CalcPointAccelerationDerivatives", model, data, Q, QDot, QDDot,
                               body_id, point_position, dv6, da6, da6_rate, update_kinematics);
  dv_dq = dv6.bottomRows(3), da_dq = da6.bottomRows(3), da_dqdot = da6_rate.bottomRows(3);
}

// A wrench W = [m; f] at p acts on DoF c as the spatial force F = [m + p x f; f]
// at the base origin: (J6^T W)_c = S_c . F for every DoF c supporting body k
// (Featherstone eq. 3.32: tau = S^T f). With dS_c/dq_j = S_j x S_c when DoF j
// is on the path from the root to c (the header comment) and
// dF/dq_j = [dm + dp x f + p x df; df], dp = S_j at p,
//   d(S_c . F)/dq_j = S_c . (dF/dq_j - [j on c's path] S_j x* F)
// (with (S_j x S_c) . F = -S_c . (S_j x* F)).
void CalcPointJacobian6DTransposeDerivative(const Model& model, Data& data, const VectorNd& Q,
                                            unsigned int body_id, const Vector3d& point_position,
                                            const SpatialVector& W, const MatrixNd* dW_dq,
                                            MatrixNd& dtau_dq, bool update_kinematics) {
  const char* fn = "CalcPointJacobian6DTransposeDerivative";
  Internal::checkData(fn, model, data);
  Internal::checkQ(fn, model, Q);
  Internal::checkBodyId(fn, model, body_id);
  Internal::checkFinite(fn, "point_position", point_position);
  checkSupportedJoints(fn, model);
  sizeDerivativeWork(model, data);
  const Eigen::Index n = model.qdot_size;
  for (int r = 0; r < 6; ++r)
    if (!std::isfinite(W[r])) Internal::throwNonFinite(fn, "W", r, W[r]);
  if (dW_dq) Internal::checkMatrixSize(fn, "dW_dq", *dW_dq, 6, n, "6 x model.qdot_size");
  resizeIfNeeded(dtau_dq, n);
  dtau_dq.setZero();
  if (update_kinematics) UpdateKinematicsCustom<double>(model, data, &Q, nullptr, nullptr);
  const unsigned int k = Internal::movableBodyOf(model, body_id);
  const Vector3d p =
      CalcBodyToBaseCoordinates<double>(model, data, Q, body_id, point_position, false);
  const Vector3d f = W.tail<3>();
  SpatialVector F;
  F << W.head<3>() + p.cross(f), f;
  MatrixNd dF = MatrixNd::Zero(6, n);
  if (dW_dq)
    for (Eigen::Index j = 0; j < n; ++j)
      dF.col(j) << dW_dq->col(j).head<3>() + p.cross(Vector3d(dW_dq->col(j).tail<3>())),
          dW_dq->col(j).tail<3>();
  for (unsigned int b = k; b != 0; b = model.lambda[b]) {
    worldMotionSubspace(model, data, b, data.X_base[b].inverse());
    for (unsigned int d = 0; d < model.mJoints[b].mDoFCount; ++d) {
      const unsigned int j = model.mJoints[b].q_index + d;
      const SpatialVector S = data.derivative_work.S.col(j);
      const Vector3d dp = S.tail<3>() + S.head<3>().cross(p);
      dF.col(j).head<3>() += dp.cross(f);
    }
  }
  for (unsigned int b = k; b != 0; b = model.lambda[b])
    for (unsigned int d = 0; d < model.mJoints[b].mDoFCount; ++d) {
      const unsigned int c = model.mJoints[b].q_index + d;
      const SpatialVector S_c = data.derivative_work.S.col(c);
      dtau_dq.row(c).noalias() = S_c.transpose() * dF;
      for (unsigned int a = b; a != 0; a = model.lambda[a])
        for (unsigned int e = 0; e < model.mJoints[a].mDoFCount; ++e) {
          const unsigned int j = model.mJoints[a].q_index + e;
          dtau_dq(c, j) -= S_c.dot(crossf(SpatialVector(data.derivative_work.S.col(j)), F));
        }
    }
}

}  // namespace RigidBodyDynamics
