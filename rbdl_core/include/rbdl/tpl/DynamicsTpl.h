/// @file
/// Definitions of the RNEA, CRBA and ABA Data forms for any scalar T
/// (Featherstone chapters 5-7); include it to call them with, e.g., an
/// AutoDiff scalar.
#ifndef RBDL_TPL_DYNAMICS_H
#define RBDL_TPL_DYNAMICS_H

#include "rbdl/Dynamics.h"
#include "rbdl/tpl/KinematicsTpl.h"

namespace RigidBodyDynamics {
namespace Internal {

/// Calls f with the motion subspace of joint i (a 6-vector, a 6x3 matrix,
/// or the custom joint's 6 x n matrix).
template <typename T, typename F>
inline void visitMotionSubspace(const Model& model, const DataTpl<T>& data, unsigned int i, F&& f) {
  const Joint& joint = model.mJoints[i];
  if (joint.mJointType == JointTypeCustom) {
    requireModelDataForCustomJoint(model, data, i);
    if constexpr (std::is_same<T, double>::value) {
      f(model.mCustomJoints[joint.custom_joint_index]->S);
    }
  } else if (joint.mDoFCount == 3) {
    f(data.multdof3_S[i]);
  } else {
    f(data.S[i]);
  }
}

/// Index (0, 1, 2) of the coordinate axis of a RevoluteX/Y/Z joint, whose
/// motion subspace is that unit rotation axis; -1 for every other joint.
inline int unitRotationAxis(const Joint& joint) {
  switch (joint.mJointType) {
    case JointTypeRevoluteX:
      return 0;
    case JointTypeRevoluteY:
      return 1;
    case JointTypeRevoluteZ:
      return 2;
    default:
      return -1;
  }
}

/// X^T F, column by column, for a 6 x k force matrix.
template <typename T, typename Mat>
inline void applyTransposeColumns(const Math::SpatialTransformTpl<T>& X, Mat& F) {
  for (Eigen::Index k = 0; k < F.cols(); ++k)
    F.col(k) = X.applyTranspose(Eigen::Matrix<T, 6, 1>(F.col(k)));
}

/// Spatial acceleration standing in for gravity at the root (Featherstone section 5.3).
template <typename T>
inline Math::SpatialVectorTpl<T> rootAccelerationFromGravity(const Model& model) {
  return Math::SpatialVectorTpl<T>(T(0), T(0), T(0), T(-model.gravity[0]), T(-model.gravity[1]),
                                   T(-model.gravity[2]));
}

/// Forward pass shared by RNEA and NonlinearEffects: v, a, body forces f.
template <typename T>
void rneaForwardPass(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                     const Math::VectorNTpl<T>& QDot, const Math::VectorNTpl<T>* QDDot,
                     const std::vector<Math::SpatialVectorTpl<T> >* f_ext) {
  data.v[0].setZero();
  data.a[0] = rootAccelerationFromGravity<T>(model);
  const unsigned int n = static_cast<unsigned int>(model.mBodies.size());
  for (unsigned int i = 1; i < n; ++i) {
    jcalc(model, data, i, Q, QDot);
    const unsigned int lambda = model.lambda[i];
    data.X_base[i] = lambda != 0 ? data.X_lambda[i] * data.X_base[lambda] : data.X_lambda[i];
    data.v[i] = data.X_lambda[i].apply(data.v[lambda]) + data.v_J[i];
    data.c[i] = data.c_J[i] + Math::crossmTpl<T>(data.v[i], data.v_J[i]);
    data.a[i] = data.X_lambda[i].apply(data.a[lambda]) + data.c[i];
    const int axis = unitRotationAxis(model.mJoints[i]);
    if (QDDot && axis >= 0) {
      data.a[i][axis] += (*QDDot)[model.mJoints[i].q_index];
    } else if (QDDot) {
      const unsigned int qi = model.mJoints[i].q_index;
      visitMotionSubspace(model, data, i, [&](const auto& S) {
        constexpr int C = std::decay_t<decltype(S)>::ColsAtCompileTime;
        data.a[i] += S * fixedSegment<C>(*QDDot, qi, S.cols());
      });
    }
    // Featherstone eq. 5.9: f_i = I_i a_i + v_i x* I_i v_i - f_ext (body coordinates).
    const auto& I = castScalar<T>(model.I[i]);
    data.f[i] = I * data.a[i] + Math::crossfTpl<T>(data.v[i], I * data.v[i]);
    if (f_ext) data.f[i] -= data.X_base[i].applyAdjoint((*f_ext)[i]);
  }
}

/// Backward pass of RNEA: tau_i = S_i^T f_i, f_lambda += X^T f_i (Table 5.1).
template <typename T>
void rneaBackwardPass(const Model& model, DataTpl<T>& data, Math::VectorNTpl<T>& Tau) {
  for (unsigned int i = static_cast<unsigned int>(model.mBodies.size()) - 1; i > 0; --i) {
    const unsigned int qi = model.mJoints[i].q_index;
    const int axis = unitRotationAxis(model.mJoints[i]);
    if (axis >= 0) {
      Tau[qi] = data.f[i][axis];
    } else {
      visitMotionSubspace(model, data, i, [&](const auto& S) {
        constexpr int C = std::decay_t<decltype(S)>::ColsAtCompileTime;
        fixedSegment<C>(Tau, qi, S.cols()).noalias() = S.transpose() * data.f[i];
      });
    }
    const unsigned int lambda = model.lambda[i];
    if (lambda != 0) data.f[lambda] += data.X_lambda[i].applyTranspose(data.f[i]);
  }
}

[[noreturn]] RBDL_DLLAPI void throwSingularJoint(const char* function, const Model& model,
                                                 unsigned int body_id, double value);

/// Passes 2 and 3 of the articulated-body algorithm (Featherstone Table 7.1),
/// shared by ForwardDynamics (with_bias) and CalcMInvTimesTau (without
/// velocity and gravity terms). Expects IA = I, pA and c from pass 1.
template <typename T>
void abaBackwardForward(const char* function, const Model& model, DataTpl<T>& data,
                        const Math::VectorNTpl<T>& Tau, Math::VectorNTpl<T>& QDDot,
                        bool with_bias) {
  typedef Math::SpatialVectorTpl<T> SVec;
  typedef Eigen::Matrix<T, 6, 6> SMat;
  const unsigned int n = static_cast<unsigned int>(model.mBodies.size());
  for (unsigned int i = n - 1; i > 0; --i) {
    const Joint& joint = model.mJoints[i];
    const unsigned int qi = joint.q_index;
    const unsigned int lambda = model.lambda[i];
    SMat Ia;
    SVec pa;
    if (joint.mJointType == JointTypeCustom) {
      requireModelDataForCustomJoint(model, data, i);
      if constexpr (std::is_same<T, double>::value) {
        CustomJoint* cj = model.mCustomJoints[joint.custom_joint_index];
        cj->U = data.IA[i] * cj->S;
        const Math::MatrixNd D = cj->S.transpose() * cj->U;
        const double det = D.determinant();
        if (!(std::fabs(det) > 0.) || !std::isfinite(det))
          throwSingularJoint(function, model, i, det);
        cj->Dinv = D.inverse();
        cj->u = Tau.segment(qi, cj->mDoFCount) - cj->S.transpose() * data.pA[i];
        if (lambda == 0) continue;
        Ia = data.IA[i] - cj->U * cj->Dinv * cj->U.transpose();
        pa = data.pA[i] + cj->U * (cj->Dinv * cj->u);
      } else {
        throw Errors::RBDLMissingImplementationError(
            std::string(function) +
            ": custom joints are only available for the scalar type double");
      }
    } else if (joint.mDoFCount == 3) {
      Eigen::Matrix<T, 6, 3>& U3 = data.multdof3_U[i];
      U3.noalias() = data.IA[i] * data.multdof3_S[i];
      const Eigen::Matrix<T, 3, 3> D = data.multdof3_S[i].transpose() * U3;
      const double det = scalarValue(T(D.determinant()));
      if (!(std::fabs(det) > 1e-300) || !std::isfinite(det))
        throwSingularJoint(function, model, i, det);
      data.multdof3_Dinv[i] = D.inverse();
      data.multdof3_u[i] =
          Tau.template segment<3>(qi) - data.multdof3_S[i].transpose() * data.pA[i];
      if (lambda == 0) continue;
      const Eigen::Matrix<T, 6, 3> UDinv = U3 * data.multdof3_Dinv[i];
      Ia = data.IA[i] - UDinv * U3.transpose();
      pa = data.pA[i] + UDinv * data.multdof3_u[i];
    } else {
      const int axis = unitRotationAxis(joint);
      if (axis >= 0) {  // S = e_axis: U is a column of IA
        data.U[i] = data.IA[i].col(axis);
        data.d[i] = data.U[i][axis];
      } else {
        data.U[i].noalias() = data.IA[i] * data.S[i];
        data.d[i] = data.S[i].dot(data.U[i]);
      }
      const double d_value = scalarValue(data.d[i]);
      if (!(d_value > 0.) || !std::isfinite(d_value))
        throwSingularJoint(function, model, i, d_value);
      data.u[i] = Tau[qi] - (axis >= 0 ? data.pA[i][axis] : T(data.S[i].dot(data.pA[i])));
      if (lambda == 0) continue;
      const SVec U_over_d = data.U[i] / data.d[i];
      Ia = data.IA[i] - U_over_d * data.U[i].transpose();
      pa = data.pA[i] + U_over_d * data.u[i];
    }
    if (with_bias) pa.noalias() += Ia * data.c[i];
    Math::TransformArticulatedInertiaToParent(data.X_lambda[i], Ia, data.IA[lambda]);
    data.pA[lambda] += data.X_lambda[i].applyTranspose(pa);
  }

  data.a[0] = with_bias ? rootAccelerationFromGravity<T>(model) : SVec(SVec::Zero());
  for (unsigned int i = 1; i < n; ++i) {
    const Joint& joint = model.mJoints[i];
    const unsigned int qi = joint.q_index;
    SVec ai = data.X_lambda[i].apply(data.a[model.lambda[i]]);
    if (with_bias) ai += data.c[i];
    if (joint.mJointType == JointTypeCustom) {
      if constexpr (std::is_same<T, double>::value) {
        CustomJoint* cj = model.mCustomJoints[joint.custom_joint_index];
        QDDot.segment(qi, cj->mDoFCount) = cj->Dinv * (cj->u - cj->U.transpose() * ai);
        ai += cj->S * QDDot.segment(qi, cj->mDoFCount);
      }
    } else if (joint.mDoFCount == 3) {
      const Eigen::Matrix<T, 3, 1> qdd3 =
          data.multdof3_Dinv[i] * (data.multdof3_u[i] - data.multdof3_U[i].transpose() * ai);
      QDDot.template segment<3>(qi) = qdd3;
      ai += data.multdof3_S[i] * qdd3;
    } else {
      QDDot[qi] = (data.u[i] - data.U[i].dot(ai)) / data.d[i];
      const int axis = unitRotationAxis(joint);
      if (axis >= 0)
        ai[axis] += QDDot[qi];
      else
        ai += data.S[i] * QDDot[qi];
    }
    data.a[i] = ai;
  }
}

}  // namespace Internal

template <typename T>
void InverseDynamics(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                     const Math::VectorNTpl<T>& QDot, const Math::VectorNTpl<T>& QDDot,
                     Math::VectorNTpl<T>& Tau,
                     const std::vector<Math::SpatialVectorTpl<T> >* f_ext) {
  const char* fn = "InverseDynamics";
  Internal::checkQ(fn, model, Q);
  Internal::checkQDot(fn, model, QDot, "QDot");
  Internal::checkQDot(fn, model, QDDot, "QDDot");
  Internal::checkVectorSize(fn, "Tau", Tau, model.qdot_size, "model.qdot_size");
  Internal::checkExternalForces(fn, model, f_ext);
  Internal::rneaForwardPass(model, data, Q, QDot, &QDDot, f_ext);
  Internal::rneaBackwardPass(model, data, Tau);
}

template <typename T>
void NonlinearEffects(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                      const Math::VectorNTpl<T>& QDot, Math::VectorNTpl<T>& Tau,
                      const std::vector<Math::SpatialVectorTpl<T> >* f_ext) {
  const char* fn = "NonlinearEffects";
  Internal::checkQ(fn, model, Q);
  Internal::checkQDot(fn, model, QDot, "QDot");
  Internal::checkVectorSize(fn, "Tau", Tau, model.qdot_size, "model.qdot_size");
  Internal::checkExternalForces(fn, model, f_ext);
  Internal::rneaForwardPass<T>(model, data, Q, QDot, nullptr, f_ext);
  Internal::rneaBackwardPass(model, data, Tau);
}

namespace Internal {

/// I [e_k; 0] for the unit rotation axis e_k (k = 0, 1, 2): column k of the
/// 6x6 inertia matrix, read off without a product.
template <typename T>
inline Math::SpatialVectorTpl<T> inertiaTimesRotationAxis(
    const Math::SpatialRigidBodyInertiaTpl<T>& I, int k) {
  Math::SpatialVectorTpl<T> f;
  if (k == 0) {
    f << I.Ixx, I.Iyx, I.Izx, T(0), -I.h[2], I.h[1];
  } else if (k == 1) {
    f << I.Iyx, I.Iyy, I.Izy, I.h[2], T(0), -I.h[0];
  } else {
    f << I.Izx, I.Izy, I.Izz, -I.h[1], I.h[0], T(0);
  }
  return f;
}

/// m.block<R, C>(row, col) when both sizes are known at compile time,
/// m.block(row, col, rows, cols) otherwise.
template <int R, int C, typename M>
inline auto fixedBlock(M& m, Eigen::Index row, Eigen::Index col, Eigen::Index rows,
                       Eigen::Index cols) {
  if constexpr (R == Eigen::Dynamic || C == Eigen::Dynamic) {
    return m.block(row, col, rows, cols);
  } else {
    (void)rows;
    (void)cols;
    return m.template block<R, C>(row, col);
  }
}

/// Writes S_j^T F (S_j the motion subspace of joint j) into H at (row, col)
/// and, when `mirror`, its transpose at (col, row). Unit axes and the
/// spherical and translation joints select rows of F instead of multiplying.
template <typename T, typename FMat>
inline void writeSubspaceProjection(const Model& model, const DataTpl<T>& data, unsigned int j,
                                    const FMat& F, Math::MatrixNTpl<T>& H, unsigned int row,
                                    unsigned int col, bool mirror) {
  constexpr int C = FMat::ColsAtCompileTime;
  const Joint& joint = model.mJoints[j];
  if (joint.mJointType != JointTypeCustom && joint.mDoFCount == 1) {
    auto block = fixedBlock<1, C>(H, row, col, 1, F.cols());
    const int axis = unitRotationAxis(joint);
    if (axis >= 0)
      block = F.row(axis);
    else
      block.noalias() = data.S[j].transpose() * F;
    if (mirror) fixedBlock<C, 1>(H, col, row, F.cols(), 1) = block.transpose();
  } else if (joint.mJointType != JointTypeCustom && joint.mDoFCount == 3) {
    auto block = fixedBlock<3, C>(H, row, col, 3, F.cols());
    if (joint.mJointType == JointTypeSpherical)
      block = F.template topRows<3>();
    else if (joint.mJointType == JointTypeTranslationXYZ)
      block = F.template bottomRows<3>();
    else
      block.noalias() = data.multdof3_S[j].transpose() * F;
    if (mirror) fixedBlock<C, 3>(H, col, row, F.cols(), 3) = block.transpose();
  } else {
    visitMotionSubspace(model, data, j, [&](const auto& Sj) {
      H.block(row, col, Sj.cols(), F.cols()).noalias() = Sj.transpose() * F;
      if (mirror)
        H.block(col, row, F.cols(), Sj.cols()) = H.block(row, col, Sj.cols(), F.cols()).transpose();
    });
  }
}

/// The columns of joint i in H (inner loop of Featherstone Table 6.2): with
/// F = Ic_i S_i on entry, H_ii = S_i^T F; F is then carried to each ancestor
/// j by X^T (6-vector transforms) and H_ji = S_j^T F, H_ij = H_ji^T.
template <typename T, typename FMat>
inline void crbaJointColumns(const Model& model, const DataTpl<T>& data, unsigned int i, FMat& F,
                             Math::MatrixNTpl<T>& H) {
  const unsigned int qi = model.mJoints[i].q_index;
  constexpr int C = FMat::ColsAtCompileTime;
  const int axis_i = unitRotationAxis(model.mJoints[i]);
  if (C == 1 && axis_i >= 0)
    H(qi, qi) = F(axis_i, 0);
  else
    writeSubspaceProjection(model, data, i, F, H, qi, qi, false);
  unsigned int j = i;
  while (model.lambda[j] != 0) {
    if constexpr (C == 1)
      F = data.X_lambda[j].applyTranspose(F);
    else
      applyTransposeColumns(data.X_lambda[j], F);
    j = model.lambda[j];
    const Joint& ancestor = model.mJoints[j];
    const int axis = unitRotationAxis(ancestor);
    const unsigned int qj = ancestor.q_index;
    if (axis >= 0) {  // the common cases, kept inline: H_ji are rows of F
      fixedBlock<1, C>(H, qj, qi, 1, F.cols()) = F.row(axis);
      fixedBlock<C, 1>(H, qi, qj, F.cols(), 1) = F.row(axis).transpose();
    } else if (C == 1 && ancestor.mJointType == JointTypeSpherical) {
      for (int k = 0; k < 3; ++k)
        H(qj + k, qi) = H(qi, qj + k) = F(k, 0);
    } else if (C == 1 && ancestor.mJointType == JointTypeTranslationXYZ) {
      for (int k = 0; k < 3; ++k)
        H(qj + k, qi) = H(qi, qj + k) = F(3 + k, 0);
    } else {
      writeSubspaceProjection(model, data, j, F, H, qj, qi, true);
    }
  }
}

}  // namespace Internal

template <typename T>
void CompositeRigidBodyAlgorithm(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                                 Math::MatrixNTpl<T>& H, bool update_kinematics) {
  const char* fn = "CompositeRigidBodyAlgorithm";
  Internal::checkMatrixSize(fn, "H", H, model.qdot_size, model.qdot_size,
                            "model.qdot_size x model.qdot_size");
  const unsigned int n = static_cast<unsigned int>(model.mBodies.size());
  if (update_kinematics) {
    Internal::checkQ(fn, model, Q);
    for (unsigned int i = 1; i < n; ++i)
      jcalc_X_lambda_S(model, data, i, Q);
  }
  for (unsigned int i = 1; i < n; ++i)
    data.Ic[i] = Internal::castScalar<T>(model.I[i]);
  // Featherstone Table 6.2; children have larger ids, so Ic[i] is complete
  // when i is reached. F = Ic S is carried up the chain as 6-vectors.
  for (unsigned int i = n - 1; i > 0; --i) {
    const Joint& joint = model.mJoints[i];
    const Math::SpatialRigidBodyInertiaTpl<T>& Ic = data.Ic[i];
    if (joint.mJointType != JointTypeCustom && joint.mDoFCount == 1) {
      const int axis = Internal::unitRotationAxis(joint);
      Math::SpatialVectorTpl<T> F =
          axis >= 0 ? Internal::inertiaTimesRotationAxis(Ic, axis) : Ic * data.S[i];
      Internal::crbaJointColumns(model, data, i, F, H);
    } else if (joint.mJointType != JointTypeCustom && joint.mDoFCount == 3) {
      Eigen::Matrix<T, 6, 3> F;
      for (int k = 0; k < 3; ++k)
        F.col(k) = joint.mJointType == JointTypeSpherical
                       ? Internal::inertiaTimesRotationAxis(Ic, k)
                       : Math::SpatialVectorTpl<T>(Ic * data.multdof3_S[i].col(k));
      Internal::crbaJointColumns(model, data, i, F, H);
    } else {
      Internal::visitMotionSubspace(model, data, i, [&](const auto& Si) {
        Internal::Matrix6C<T, Eigen::Dynamic> F(6, Si.cols());
        for (Eigen::Index k = 0; k < Si.cols(); ++k)
          F.col(k) = Ic * Math::SpatialVectorTpl<T>(Si.col(k));
        Internal::crbaJointColumns(model, data, i, F, H);
      });
    }
    const unsigned int lambda = model.lambda[i];
    if (lambda != 0) data.Ic[lambda] += data.X_lambda[i].applyTranspose(data.Ic[i]);
  }
}

namespace Internal {

/// ABA without the argument checks (Featherstone Table 7.1); ForwardDynamics
/// is this plus the checks. Exposed for the benchmark of the checks' cost.
template <typename T>
void forwardDynamicsUnchecked(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                              const Math::VectorNTpl<T>& QDot, const Math::VectorNTpl<T>& Tau,
                              Math::VectorNTpl<T>& QDDot,
                              const std::vector<Math::SpatialVectorTpl<T> >* f_ext) {
  // Pass 1: velocities, bias terms, rigid inertias.
  data.v[0].setZero();
  const unsigned int n = static_cast<unsigned int>(model.mBodies.size());
  for (unsigned int i = 1; i < n; ++i) {
    jcalc(model, data, i, Q, QDot);
    const unsigned int lambda = model.lambda[i];
    data.X_base[i] = lambda != 0 ? data.X_lambda[i] * data.X_base[lambda] : data.X_lambda[i];
    data.v[i] = data.X_lambda[i].apply(data.v[lambda]) + data.v_J[i];
    data.c[i] = data.c_J[i] + Math::crossmTpl<T>(data.v[i], data.v_J[i]);
    const auto& I = castScalar<T>(model.I[i]);
    I.setSpatialMatrix(data.IA[i]);
    data.pA[i] = Math::crossfTpl<T>(data.v[i], I * data.v[i]);
    if (f_ext) data.pA[i] -= data.X_base[i].applyAdjoint((*f_ext)[i]);
  }
  abaBackwardForward("ForwardDynamics", model, data, Tau, QDDot, true);
}

}  // namespace Internal

template <typename T>
void ForwardDynamics(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                     const Math::VectorNTpl<T>& QDot, const Math::VectorNTpl<T>& Tau,
                     Math::VectorNTpl<T>& QDDot,
                     const std::vector<Math::SpatialVectorTpl<T> >* f_ext) {
  const char* fn = "ForwardDynamics";
  Internal::checkQ(fn, model, Q);
  Internal::checkQDot(fn, model, QDot, "QDot");
  Internal::checkQDot(fn, model, Tau, "Tau");
  Internal::checkVectorSize(fn, "QDDot", QDDot, model.qdot_size, "model.qdot_size");
  Internal::checkExternalForces(fn, model, f_ext);
  Internal::forwardDynamicsUnchecked(model, data, Q, QDot, Tau, QDDot, f_ext);
}

template <typename T>
void CalcMInvTimesTau(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                      const Math::VectorNTpl<T>& Tau, Math::VectorNTpl<T>& QDDot,
                      bool update_kinematics) {
  const char* fn = "CalcMInvTimesTau";
  Internal::checkQDot(fn, model, Tau, "Tau");
  Internal::checkVectorSize(fn, "QDDot", QDDot, model.qdot_size, "model.qdot_size");
  const unsigned int n = static_cast<unsigned int>(model.mBodies.size());
  if (update_kinematics) {
    Internal::checkQ(fn, model, Q);
    for (unsigned int i = 1; i < n; ++i)
      jcalc_X_lambda_S(model, data, i, Q);
  }
  for (unsigned int i = 1; i < n; ++i) {
    Internal::castScalar<T>(model.I[i]).setSpatialMatrix(data.IA[i]);
    data.pA[i].setZero();
  }
  Internal::abaBackwardForward(fn, model, data, Tau, QDDot, false);
}

}  // namespace RigidBodyDynamics

#endif
