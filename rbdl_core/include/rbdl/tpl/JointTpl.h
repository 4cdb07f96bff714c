/// @file
/// Joint calculations (Featherstone Table 4.1) for a scalar T, and the
/// sizing of DataTpl<T>. Included by the library's explicit instantiation
/// unit and by users who instantiate the algorithms for other scalars.
#ifndef RBDL_TPL_JOINT_H
#define RBDL_TPL_JOINT_H

#include <limits>

#include "rbdl/tpl/Common.h"
#include "rbdl/tpl/SinCos.h"

namespace RigidBodyDynamics {
namespace Internal {

/// The entries of body i that do not depend on the state: the motion
/// subspace of a built-in joint (S or multdof3_S) and Ic = I.
template <typename T>
void initBodyEntries(const Model& model, DataTpl<T>& data, size_t i) {
  const Joint& joint = model.mJoints[i];
  if (joint.mJointType != JointTypeCustom) {
    if (joint.mDoFCount == 1) {
      data.S[i] = joint.mJointAxes[0].template cast<T>();
    } else if (joint.mJointType == JointTypeSpherical) {
      // qdot of a spherical joint is the angular velocity in body coordinates.
      data.multdof3_S[i].template topRows<3>().setIdentity();
    } else if (joint.mDoFCount == 3) {
      for (int k = 0; k < 3; ++k)
        data.multdof3_S[i].col(k) = joint.mJointAxes[k].template cast<T>();
    }
  }
  data.Ic[i] = model.I[i].template cast<T>();
}

}  // namespace Internal

template <typename T>
void DataTpl<T>::resize(const Model& model) {
  const size_t n = model.mBodies.size();
  const SpatialVector zero = SpatialVector::Zero();
  v.assign(n, zero);
  a.assign(n, zero);
  v_J.assign(n, zero);
  c_J.assign(n, zero);
  S.assign(n, zero);
  multdof3_S.assign(n, Matrix63::Zero());
  X_J.assign(n, SpatialTransform());
  X_lambda.assign(n, SpatialTransform());
  X_base.assign(n, SpatialTransform());
  c.assign(n, zero);
  pA.assign(n, zero);
  U.assign(n, zero);
  IA.assign(n, SpatialMatrix::Zero());
  d = VectorN::Zero(n);
  u = VectorN::Zero(n);
  multdof3_U.assign(n, Matrix63::Zero());
  multdof3_Dinv.assign(n, Matrix3::Zero());
  multdof3_u.assign(n, Vector3::Zero());
  f.assign(n, zero);
  Ic.assign(n, SpatialRigidBodyInertia());
  Ic_base.assign(n, SpatialRigidBodyInertia());
  S_base.setZero(6, model.qdot_size);
  hc.assign(n, zero);
  hdotc.assign(n, zero);
  // Emptied (releasing the memory of a previous model): the derivative
  // algorithms size the parts they use on their first call on this Data.
  derivative_work = DerivativeWork();
  for (size_t i = 1; i < n; ++i)
    Internal::initBodyEntries(model, *this, i);
  model_revision = model.structure_revision;
  members_sized = true;
}

namespace Internal {

/// Axis indices (0 = x, 1 = y, 2 = z) of the three rotations of an Euler
/// joint, in the order of its coordinates: E = R_a2(q2) R_a1(q1) R_a0(q0).
inline void eulerAxes(JointType type, int axes[3]) {
  switch (type) {
    case JointTypeEulerZYX:
      axes[0] = 2, axes[1] = 1, axes[2] = 0;
      break;
    case JointTypeEulerXYZ:
      axes[0] = 0, axes[1] = 1, axes[2] = 2;
      break;
    case JointTypeEulerYXZ:
      axes[0] = 1, axes[1] = 0, axes[2] = 2;
      break;
    default:
      axes[0] = 2, axes[1] = 0, axes[2] = 1;
      break;  // EulerZXY
  }
}

/// The signed coordinate axis of body i's joint (Model::joint_rotation_axis,
/// classified by AddBody with unitRotationAxis(const Joint&)).
inline CoordinateRotationAxis unitRotationAxis(const Model& model, unsigned int i) {
  return model.joint_rotation_axis[i];
}

template <typename T>
inline Eigen::Matrix<T, 3, 1> unitAxis(int axis) {
  Eigen::Matrix<T, 3, 1> e = Eigen::Matrix<T, 3, 1>::Zero();
  e[axis] = T(1);
  return e;
}

/// jcalc of a rotation about the signed coordinate axis `unit_axis` (see
/// unitRotationAxis): X_J, X_lambda and, with qdot, v_J and c_J = 0.
template <typename T>
EIGEN_ALWAYS_INLINE void jcalcCoordinateRotation(const Model& model, DataTpl<T>& data,
                                                 unsigned int i, CoordinateRotationAxis unit_axis,
                                                 const Math::VectorNTpl<T>& q,
                                                 const Math::VectorNTpl<T>* qdot) {
  const unsigned int qi = model.mJoints[i].q_index;
  const int axis = unit_axis.index;
  T s, c;
  sinCos(q[qi], s, c);
  // A rotation about -e_k by q is one about e_k by -q.
  s = T(unit_axis.sign) * s;
  // E = R_axis(q) (Featherstone eq. 2.19): identity on `axis`, a plane
  // rotation on the other two, so X_J X_T needs only 12 products of E.
  const int b = nextAxis(axis), d = nextAxis(b);
  Math::SpatialTransformTpl<T>& XJ = data.X_J[i];
  XJ.E.setZero();
  XJ.E(axis, axis) = T(1);
  XJ.E(b, b) = c;
  XJ.E(d, d) = c;
  XJ.E(b, d) = s;
  XJ.E(d, b) = -s;
  XJ.r.setZero();
  if (qdot) {
    data.v_J[i].setZero();
    data.v_J[i][axis] = T(unit_axis.sign) * (*qdot)[qi];
    data.c_J[i].setZero();
  }
  const auto& XT = castScalar<T>(model.X_T[i]);
  Math::SpatialTransformTpl<T>& X = data.X_lambda[i];
  X.E.row(axis) = XT.E.row(axis);
  X.E.row(b) = c * XT.E.row(b) + s * XT.E.row(d);
  X.E.row(d) = c * XT.E.row(d) - s * XT.E.row(b);
  X.r = XT.r;
}

/// Position-level joint calculation; with qdot also v_J and c_J.
template <typename T>
void jcalcImpl(const Model& model, DataTpl<T>& data, unsigned int i, const Math::VectorNTpl<T>& q,
               const Math::VectorNTpl<T>* qdot) {
  typedef Eigen::Matrix<T, 3, 1> Vec3;
  typedef Eigen::Matrix<T, 3, 3> Mat3;
  const Joint& joint = model.mJoints[i];
  const unsigned int qi = joint.q_index;
  Math::SpatialTransformTpl<T>& XJ = data.X_J[i];
  if (const CoordinateRotationAxis unit_axis = unitRotationAxis(model, i)) {
    jcalcCoordinateRotation(model, data, i, unit_axis, q, qdot);
    return;
  }
  switch (joint.mJointType) {
    case JointTypeRevolute:
    case JointTypePrismatic:
    case JointTypeHelical: {
      const Vec3 rot = joint.mJointAxes[0].template head<3>().template cast<T>();
      const Vec3 trans = joint.mJointAxes[0].template tail<3>().template cast<T>();
      if (joint.mJointType == JointTypePrismatic) {
        XJ.E.setIdentity();
      } else {
        XJ.E = Math::RotationTpl<T>(q[qi], rot);
      }
      XJ.r = trans * q[qi];
      if (joint.mJointType == JointTypeHelical) {
        // The translation axis turns with the child frame (Featherstone Table 4.1).
        data.S[i].template head<3>() = rot;
        data.S[i].template tail<3>() = XJ.E * trans;
      }
      if (qdot) {
        const T qd = (*qdot)[qi];
        data.v_J[i] = data.S[i] * qd;
        data.c_J[i].setZero();
        if (joint.mJointType == JointTypeHelical)
          data.c_J[i].template tail<3>() = -qd * qd * rot.cross(Vec3(XJ.E * trans));
      }
      break;
    }
    case JointTypeSpherical: {
      XJ.E =
          Math::QuaternionToMatrixTpl<T>(q[qi], q[qi + 1], q[qi + 2], q[model.multdof3_w_index[i]]);
      XJ.r.setZero();
      if (qdot) {
        data.v_J[i].template head<3>() = qdot->template segment<3>(qi);
        data.v_J[i].template tail<3>().setZero();
        data.c_J[i].setZero();
      }
      break;
    }
    case JointTypeEulerZYX:
    case JointTypeEulerXYZ:
    case JointTypeEulerYXZ:
    case JointTypeEulerZXY: {
      int ax[3];
      eulerAxes(joint.mJointType, ax);
      const Mat3 R1 = Math::RotationAboutAxisTpl<T>(ax[1], q[qi + 1]);
      const Mat3 R2 = Math::RotationAboutAxisTpl<T>(ax[2], q[qi + 2]);
      XJ.E = R2 * R1 * Math::RotationAboutAxisTpl<T>(ax[0], q[qi]);
      XJ.r.setZero();
      // Angular velocity in child coordinates: w = R2 R1 e0 qd0 + R2 e1 qd1 + e2 qd2.
      const Vec3 e2 = unitAxis<T>(ax[2]);
      const Vec3 col1 = R2 * unitAxis<T>(ax[1]);
      const Vec3 col0 = R2 * (R1 * unitAxis<T>(ax[0]));
      Eigen::Matrix<T, 6, 3>& S3 = data.multdof3_S[i];
      S3.setZero();
      S3.template block<3, 1>(0, 0) = col0;
      S3.template block<3, 1>(0, 1) = col1;
      S3.template block<3, 1>(0, 2) = e2;
      if (qdot) {
        const T qd0 = (*qdot)[qi], qd1 = (*qdot)[qi + 1], qd2 = (*qdot)[qi + 2];
        data.v_J[i] = S3 * qdot->template segment<3>(qi);
        // c_J = dS/dt qdot, using d/dt (R_a(q) x) = -qd e_a x (R_a(q) x).
        const Vec3 dcol0 = -qd2 * e2.cross(col0) - qd1 * col1.cross(col0);
        const Vec3 dcol1 = -qd2 * e2.cross(col1);
        data.c_J[i].template head<3>() = dcol0 * qd0 + dcol1 * qd1;
        data.c_J[i].template tail<3>().setZero();
      }
      break;
    }
    case JointTypeTranslationXYZ: {
      XJ.E.setIdentity();
      XJ.r = q.template segment<3>(qi);
      if (qdot) {
        data.v_J[i].template head<3>().setZero();
        data.v_J[i].template tail<3>() = qdot->template segment<3>(qi);
        data.c_J[i].setZero();
      }
      break;
    }
    case JointTypeCustom: {
      if constexpr (std::is_same<T, double>::value) {
        if (!isModelOwnData(model, data))
          throw Errors::RBDLMissingImplementationError(
              "custom joint of body '" + model.GetBodyName(i) +
              "': custom joints write into the Model (RBDL's CustomJoint contract) and can only "
              "be evaluated with the RBDL-style functions on the Model's own state");
        CustomJoint* custom = model.mCustomJoints[joint.custom_joint_index];
        Model& mutable_model = const_cast<Model&>(model);
        if (qdot) {
          // RBDL 3.3's Model has no X_J: its custom joints write X_lambda
          // themselves, older ones write X_J and leave X_lambda to the
          // library. A NaN marker in X_lambda tells which one this joint is.
          Math::SpatialTransform& X_lambda = data.X_lambda[i];
          X_lambda.E(0, 0) = X_lambda.r(0) = std::numeric_limits<double>::quiet_NaN();
          custom->jcalc(mutable_model, i, q, *qdot);
          const bool wrote_E = !std::isnan(X_lambda.E(0, 0)), wrote_r = !std::isnan(X_lambda.r(0));
          if (wrote_E != wrote_r)
            throw Errors::RBDLError("custom joint of body '" + model.GetBodyName(i) +
                                    "': jcalc wrote only part of model.X_lambda; expected "
                                    "X_lambda = X_J * X_T in full, or X_J alone");
          if (wrote_E)
            data.X_J[i] = X_lambda * model.X_T[i].inverse();
          else
            X_lambda = data.X_J[i] * model.X_T[i];
        } else {
          custom->jcalc_X_lambda_S(mutable_model, i, q);
        }
        return;
      } else {
        throw Errors::RBDLMissingImplementationError(
            "custom joint of body '" + model.GetBodyName(i) +
            "': custom joints are only available for the scalar type double");
      }
    }
    default: {
      std::ostringstream msg;
      msg << "jcalc: joint " << i << " (body '" << model.GetBodyName(i)
          << "') has unsupported joint type " << joint.mJointType;
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
  }
  data.X_lambda[i] = XJ * castScalar<T>(model.X_T[i]);
}

/// The checks of the public jcalc forms: a Data of this model, a movable
/// body's joint, and q (and qdot) of the model's sizes.
template <typename T>
void checkJointCall(const char* function, const Model& model, DataTpl<T>& data,
                    unsigned int joint_id, const Math::VectorNTpl<T>& q,
                    const Math::VectorNTpl<T>* qdot) {
  checkData(function, model, data);
  if (joint_id == 0 || joint_id >= model.mBodies.size()) {
    std::ostringstream msg;
    msg << function << ": expected a joint id in [1, " << model.mBodies.size() - 1
        << "] (a movable body), got " << joint_id;
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  checkVectorSize(function, "q", q, model.q_size, "model.q_size");
  if (qdot) checkVectorSize(function, "qdot", *qdot, model.qdot_size, "model.qdot_size");
}

}  // namespace Internal

/// Joint calculation for joint i: X_J, X_lambda, S, v_J and c_J (Data form).
template <typename T>
void jcalc(const Model& model, DataTpl<T>& data, unsigned int joint_id,
           const Math::VectorNTpl<T>& q, const Math::VectorNTpl<T>& qdot) {
  Internal::checkJointCall<T>("jcalc", model, data, joint_id, q, &qdot);
  Internal::jcalcImpl<T>(model, data, joint_id, q, &qdot);
}

/// Position-level joint calculation for joint i: X_J, X_lambda and S (Data form).
template <typename T>
void jcalc_X_lambda_S(const Model& model, DataTpl<T>& data, unsigned int joint_id,
                      const Math::VectorNTpl<T>& q) {
  Internal::checkJointCall<T>("jcalc_X_lambda_S", model, data, joint_id, q, nullptr);
  Internal::jcalcImpl<T>(model, data, joint_id, q, nullptr);
}

namespace Internal {

/// X_base_i = X_lambda_i X_base_lambda: the transform from base to body i
/// coordinates (X_lambda_i for a child of the root).
template <typename T>
inline void updateBaseTransform(const Model& model, DataTpl<T>& data, unsigned int i) {
  const unsigned int lambda = model.lambda[i];
  data.X_base[i] = lambda != 0 ? data.X_lambda[i] * data.X_base[lambda] : data.X_lambda[i];
}

/// One body of a velocity-level forward pass (Featherstone Table 5.1, lines
/// 4-6): the joint calculation, X_base_i = X_lambda_i X_base_lambda, the
/// velocity v_i = X_lambda_i v_lambda + v_J (body coordinates, rad/s and m/s)
/// and the bias c_i = c_J + v_i x v_J. For a rotation about a signed
/// coordinate axis (unitRotationAxis), v_J = +-e_k qdot_i and c_J = 0, so v_J
/// adds to one entry and v_i x v_J has four non-zero entries.
template <typename T>
inline void forwardVelocityStep(const Model& model, DataTpl<T>& data, unsigned int i,
                                const Math::VectorNTpl<T>& q, const Math::VectorNTpl<T>& qdot) {
  const CoordinateRotationAxis joint_axis = unitRotationAxis(model, i);
  if (joint_axis)
    jcalcCoordinateRotation(model, data, i, joint_axis, q, &qdot);
  else
    jcalcImpl<T>(model, data, i, q, &qdot);
  updateBaseTransform(model, data, i);
  const unsigned int lambda = model.lambda[i];
  // AD scalars take the general path: its products keep the derivative
  // vectors of all six entries sized alike (see SpatialTransformTpl::apply).
  const CoordinateRotationAxis unit_axis =
      std::is_floating_point<T>::value ? joint_axis : CoordinateRotationAxis{-1, 1.};
  if (!unit_axis) {
    data.v[i] = data.X_lambda[i].apply(data.v[lambda]) + data.v_J[i];
    data.c[i] = data.c_J[i] + Math::crossmTpl<T>(data.v[i], data.v_J[i]);
    return;
  }
  const int axis = unit_axis.index;
  const T qd = T(unit_axis.sign) * qdot[model.mJoints[i].q_index];  // v_J = qd e_axis
  Math::SpatialVectorTpl<T>& v = data.v[i];
  v = data.X_lambda[i].apply(data.v[lambda]);
  v[axis] += qd;
  // a x e_k = (a_{k+2}) e_{k+1} - (a_{k+1}) e_{k+2}, for the angular and the linear part
  // (eq. 2.31). One case per axis keeps the entries in registers.
  const T zero(0);
  switch (axis) {
    case 0:
      data.c[i] = spatialVectorOf<T>(zero, qd * v[2], -qd * v[1], zero, qd * v[5], -qd * v[4]);
      break;
    case 1:
      data.c[i] = spatialVectorOf<T>(-qd * v[2], zero, qd * v[0], -qd * v[5], zero, qd * v[3]);
      break;
    default:
      data.c[i] = spatialVectorOf<T>(qd * v[1], -qd * v[0], zero, qd * v[4], -qd * v[3], zero);
      break;
  }
}

}  // namespace Internal

}  // namespace RigidBodyDynamics

#endif
