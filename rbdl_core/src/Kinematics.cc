// Sinew: RBDL-style kinematics functions (the Model's own state) and
// inverse kinematics.
#include "rbdl/Kinematics.h"

#include <limits>
#include <sstream>

#include "rbdl/rbdl_errors.h"
#include "rbdl/rbdl_utils.h"
#include "rbdl/tpl/Common.h"

namespace RigidBodyDynamics {

using namespace Math;

namespace {
/// Keeps FixedBody::mBaseTransform of the Model's own state current.
void updateFixedBodyBaseTransforms(Model& model) {
  for (FixedBody& fbody : model.mFixedBodies)
    fbody.mBaseTransform = fbody.mParentTransform * model.X_base[fbody.mMovableParent];
}
}  // namespace

namespace Internal {

/// Q "plus" a joint-velocity step delta: coordinates add, except spherical
/// joints, whose step is a body-frame rotation vector (q <- q * exp(delta)).
VectorNd integrateJointStep(const Model& model, const VectorNd& Q, const VectorNd& delta) {
  VectorNd Qnext = Q;
  for (unsigned int i = 1; i < model.mJoints.size(); ++i) {
    const Joint& joint = model.mJoints[i];
    if (joint.mJointType == JointTypeSpherical) {
      const Vector3d omega = delta.segment<3>(joint.q_index);
      const double angle = omega.norm();
      Quaternion next = model.GetQuaternion(i, Q);
      if (angle > 0.) next = next * Quaternion::fromAxisAngle(omega / angle, angle);
      next.normalize();
      model.SetQuaternion(i, next, Qnext);
      continue;
    }
    const unsigned int dofs = joint.mJointType == JointTypeCustom
                                  ? model.mCustomJoints[joint.custom_joint_index]->mDoFCount
                                  : joint.mDoFCount;
    Qnext.segment(joint.q_index, dofs) += delta.segment(joint.q_index, dofs);
  }
  return Qnext;
}

}  // namespace Internal

void UpdateKinematics(Model& model, const VectorNd& Q, const VectorNd& QDot,
                      const VectorNd& QDDot) {
  UpdateKinematics<double>(model, model.internalData(), Q, QDot, QDDot);
  updateFixedBodyBaseTransforms(model);
}

void UpdateKinematicsCustom(Model& model, const VectorNd* Q, const VectorNd* QDot,
                            const VectorNd* QDDot) {
  UpdateKinematicsCustom<double>(model, model.internalData(), Q, QDot, QDDot);
  if (Q) updateFixedBodyBaseTransforms(model);
}

void UpdateKinematicsFromBody(Model& model, unsigned int first_body, const VectorNd* Q,
                              const VectorNd* QDot, const VectorNd* QDDot) {
  UpdateKinematicsFromBody<double>(model, model.internalData(), first_body, Q, QDot, QDDot);
  if (Q) updateFixedBodyBaseTransforms(model);
}

Vector3d CalcBodyToBaseCoordinates(Model& model, const VectorNd& Q, unsigned int body_id,
                                   const Vector3d& body_point_position, bool update_kinematics) {
  return CalcBodyToBaseCoordinates<double>(model, model.internalData(), Q, body_id,
                                           body_point_position, update_kinematics);
}

Vector3d CalcBaseToBodyCoordinates(Model& model, const VectorNd& Q, unsigned int body_id,
                                   const Vector3d& base_point_position, bool update_kinematics) {
  return CalcBaseToBodyCoordinates<double>(model, model.internalData(), Q, body_id,
                                           base_point_position, update_kinematics);
}

Matrix3d CalcBodyWorldOrientation(Model& model, const VectorNd& Q, const unsigned int body_id,
                                  bool update_kinematics) {
  return CalcBodyWorldOrientation<double>(model, model.internalData(), Q, body_id,
                                          update_kinematics);
}

void CalcPointJacobian(Model& model, const VectorNd& Q, unsigned int body_id,
                       const Vector3d& point_position, MatrixNd& G, bool update_kinematics) {
  CalcPointJacobian<double>(model, model.internalData(), Q, body_id, point_position, G,
                            update_kinematics);
}

void CalcPointJacobian6D(Model& model, const VectorNd& Q, unsigned int body_id,
                         const Vector3d& point_position, MatrixNd& G, bool update_kinematics) {
  CalcPointJacobian6D<double>(model, model.internalData(), Q, body_id, point_position, G,
                              update_kinematics);
}

void CalcBodySpatialJacobian(Model& model, const VectorNd& Q, unsigned int body_id, MatrixNd& G,
                             bool update_kinematics) {
  CalcBodySpatialJacobian<double>(model, model.internalData(), Q, body_id, G, update_kinematics);
}

Vector3d CalcPointVelocity(Model& model, const VectorNd& Q, const VectorNd& QDot,
                           unsigned int body_id, const Vector3d& point_position,
                           bool update_kinematics) {
  return CalcPointVelocity<double>(model, model.internalData(), Q, QDot, body_id, point_position,
                                   update_kinematics);
}

SpatialVector CalcPointVelocity6D(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                  unsigned int body_id, const Vector3d& point_position,
                                  bool update_kinematics) {
  return CalcPointVelocity6D<double>(model, model.internalData(), Q, QDot, body_id, point_position,
                                     update_kinematics);
}

Vector3d CalcPointAcceleration(Model& model, const VectorNd& Q, const VectorNd& QDot,
                               const VectorNd& QDDot, unsigned int body_id,
                               const Vector3d& point_position, bool update_kinematics) {
  return CalcPointAcceleration<double>(model, model.internalData(), Q, QDot, QDDot, body_id,
                                       point_position, update_kinematics);
}

SpatialVector CalcPointAcceleration6D(Model& model, const VectorNd& Q, const VectorNd& QDot,
                                      const VectorNd& QDDot, unsigned int body_id,
                                      const Vector3d& point_position, bool update_kinematics) {
  return CalcPointAcceleration6D<double>(model, model.internalData(), Q, QDot, QDDot, body_id,
                                         point_position, update_kinematics);
}

bool InverseKinematics(Model& model, const VectorNd& Qinit,
                       const std::vector<unsigned int>& body_id,
                       const std::vector<Vector3d>& body_point,
                       const std::vector<Vector3d>& target_pos, VectorNd& Qres, double step_tol,
                       double lambda, unsigned int max_iter) {
  if (body_id.size() != body_point.size() || body_id.size() != target_pos.size()) {
    std::ostringstream msg;
    msg << "InverseKinematics: body_id, body_point and target_pos must have the same length, "
           "got "
        << body_id.size() << ", " << body_point.size() << " and " << target_pos.size();
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  if (Qinit.size() != model.q_size) {
    std::ostringstream msg;
    msg << "InverseKinematics: Qinit has " << Qinit.size() << " entries, expected " << model.q_size
        << " (model.q_size)";
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  const unsigned int rows = static_cast<unsigned int>(3 * body_id.size());
  MatrixNd J = MatrixNd::Zero(rows, model.qdot_size);
  VectorNd e = VectorNd::Zero(rows);
  MatrixNd G(3, model.qdot_size);
  Qres = Qinit;
  for (unsigned int it = 0; it < max_iter; ++it) {
    UpdateKinematicsCustom(model, &Qres, NULL, NULL);
    for (unsigned int k = 0; k < body_id.size(); ++k) {
      G.setZero();
      CalcPointJacobian(model, Qres, body_id[k], body_point[k], G, false);
      const Vector3d point_base =
          CalcBodyToBaseCoordinates(model, Qres, body_id[k], body_point[k], false);
      J.block(3 * k, 0, 3, model.qdot_size) = G;
      e.segment<3>(3 * k) = target_pos[k] - point_base;
    }
    if (e.norm() < step_tol) return true;
    // Damped least squares: dq = J^T (J J^T + lambda^2 1)^-1 e.
    MatrixNd JJT = J * J.transpose();
    JJT.diagonal().array() += lambda * lambda;
    const VectorNd z = JJT.colPivHouseholderQr().solve(e);
    const VectorNd delta_theta = J.transpose() * z;
    Qres = Internal::integrateJointStep(model, Qres, delta_theta);
    if (delta_theta.norm() < step_tol) return true;
  }
  return false;
}

Vector3d CalcAngularVelocityfromMatrix(const Matrix3d& RotMat) {
  const double tol = 1e-12;
  const Vector3d l(RotMat(2, 1) - RotMat(1, 2), RotMat(0, 2) - RotMat(2, 0),
                   RotMat(1, 0) - RotMat(0, 1));
  if (l.norm() > tol) {
    const double preFactor = std::atan2(l.norm(), RotMat.trace() - 1.) / l.norm();
    return Vector3d(preFactor * l);
  }
  if (RotMat(0, 0) > 0. && RotMat(1, 1) > 0. && RotMat(2, 2) > 0.) return Vector3d::Zero();
  const double preFactor = M_PI / 2.;
  return Vector3d(preFactor * (RotMat(0, 0) + 1.), preFactor * (RotMat(1, 1) + 1.),
                  preFactor * (RotMat(2, 2) + 1.));
}

InverseKinematicsConstraintSet::InverseKinematicsConstraintSet()
    : num_constraints(0),
      lambda(1e-9),
      num_steps(0),
      max_steps(300),
      step_tol(1e-12),
      constraint_tol(1e-12),
      error_norm(0.),
      delta_q_norm(0.) {}

unsigned int InverseKinematicsConstraintSet::addConstraint(
    ConstraintType type, unsigned int body_id, const Vector3d& body_point,
    const Vector3d& target_pos, const Matrix3d& target_orientation, unsigned int rows) {
  constraint_type.push_back(type);
  body_ids.push_back(body_id);
  body_points.push_back(body_point);
  target_positions.push_back(target_pos);
  target_orientations.push_back(target_orientation);
  constraint_row_index.push_back(num_constraints);
  num_constraints += rows;
  return static_cast<unsigned int>(constraint_type.size()) - 1;
}

unsigned int InverseKinematicsConstraintSet::AddPointConstraint(unsigned int body_id,
                                                                const Vector3d& body_point,
                                                                const Vector3d& target_pos) {
  return addConstraint(ConstraintTypePosition, body_id, body_point, target_pos, Matrix3d::Zero(),
                       3);
}
unsigned int InverseKinematicsConstraintSet::AddPointConstraintXY(unsigned int body_id,
                                                                  const Vector3d& body_point,
                                                                  const Vector3d& target_pos) {
  return addConstraint(ConstraintTypePositionXY, body_id, body_point, target_pos, Matrix3d::Zero(),
                       2);
}
unsigned int InverseKinematicsConstraintSet::AddPointConstraintZ(unsigned int body_id,
                                                                 const Vector3d& body_point,
                                                                 const Vector3d& target_pos) {
  return addConstraint(ConstraintTypePositionZ, body_id, body_point, target_pos, Matrix3d::Zero(),
                       1);
}
unsigned int InverseKinematicsConstraintSet::AddPointConstraintCoMXY(unsigned int body_id,
                                                                     const Vector3d& target_pos) {
  return addConstraint(ConstraintTypePositionCoMXY, body_id, Vector3d::Zero(), target_pos,
                       Matrix3d::Zero(), 2);
}
unsigned int InverseKinematicsConstraintSet::AddOrientationConstraint(
    unsigned int body_id, const Matrix3d& target_orientation) {
  return addConstraint(ConstraintTypeOrientation, body_id, Vector3d::Zero(), Vector3d::Zero(),
                       target_orientation, 3);
}
unsigned int InverseKinematicsConstraintSet::AddFullConstraint(unsigned int body_id,
                                                               const Vector3d& body_point,
                                                               const Vector3d& target_pos,
                                                               const Matrix3d& target_orientation) {
  return addConstraint(ConstraintTypeFull, body_id, body_point, target_pos, target_orientation, 6);
}

unsigned int InverseKinematicsConstraintSet::ClearConstraints() {
  constraint_type.clear();
  body_ids.clear();
  body_points.clear();
  target_positions.clear();
  target_orientations.clear();
  constraint_row_index.clear();
  num_constraints = 0;
  return 0;
}

bool InverseKinematics(Model& model, const VectorNd& Qinit, InverseKinematicsConstraintSet& CS,
                       VectorNd& Qres) {
  if (Qinit.size() != model.q_size) {
    std::ostringstream msg;
    msg << "InverseKinematics: Qinit has " << Qinit.size() << " entries, expected " << model.q_size
        << " (model.q_size)";
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  for (unsigned int id : CS.body_ids)
    if (!model.IsBodyId(id)) {
      std::ostringstream msg;
      msg << "InverseKinematics: constraint set names body id " << id
          << ", which is not a body of the model";
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
  Qres = Qinit;
  CS.J = MatrixNd::Zero(CS.num_constraints, model.qdot_size);
  CS.e = VectorNd::Zero(CS.num_constraints);
  CS.G = MatrixNd::Zero(6, model.qdot_size);
  MatrixNd G3(3, model.qdot_size);
  const VectorNd qdot_zero = VectorNd::Zero(model.qdot_size);
  for (CS.num_steps = 0; CS.num_steps < CS.max_steps; ++CS.num_steps) {
    UpdateKinematicsCustom(model, &Qres, NULL, NULL);
    for (unsigned int k = 0; k < CS.body_ids.size(); ++k) {
      const unsigned int row = CS.constraint_row_index[k];
      const unsigned int id = CS.body_ids[k];
      const InverseKinematicsConstraintSet::ConstraintType type = CS.constraint_type[k];
      if (type == InverseKinematicsConstraintSet::ConstraintTypePositionCoMXY) {
        // Centre-of-mass Jacobian: mass-weighted point Jacobians of all bodies.
        double mass = 0.;
        Vector3d com;
        Utils::CalcCenterOfMass(model, Qres, qdot_zero, NULL, mass, com, NULL, NULL, NULL, NULL,
                                false);
        MatrixNd Jcom = MatrixNd::Zero(3, model.qdot_size);
        for (unsigned int b = 1; b < model.mBodies.size(); ++b) {
          if (model.mBodies[b].mMass == 0.) continue;
          G3.setZero();
          CalcPointJacobian(model, Qres, b, model.mBodies[b].mCenterOfMass, G3, false);
          Jcom += model.mBodies[b].mMass / mass * G3;
        }
        CS.J.block(row, 0, 2, model.qdot_size) = Jcom.topRows(2);
        CS.e.segment<2>(row) = (CS.target_positions[k] - com).head<2>();
        continue;
      }
      CS.G.setZero();
      CalcPointJacobian6D(model, Qres, id, CS.body_points[k], CS.G, false);
      const Vector3d pos = CalcBodyToBaseCoordinates(model, Qres, id, CS.body_points[k], false);
      const Vector3d pos_error = CS.target_positions[k] - pos;
      Vector3d angular_error = Vector3d::Zero();
      if (type == InverseKinematicsConstraintSet::ConstraintTypeOrientation ||
          type == InverseKinematicsConstraintSet::ConstraintTypeFull) {
        const Matrix3d R = CalcBodyWorldOrientation(model, Qres, id, false);
        angular_error = R.transpose() *
                        CalcAngularVelocityfromMatrix(R * CS.target_orientations[k].transpose());
      }
      switch (type) {
        case InverseKinematicsConstraintSet::ConstraintTypePosition:
          CS.J.block(row, 0, 3, model.qdot_size) = CS.G.bottomRows(3);
          CS.e.segment<3>(row) = pos_error;
          break;
        case InverseKinematicsConstraintSet::ConstraintTypeOrientation:
          CS.J.block(row, 0, 3, model.qdot_size) = CS.G.topRows(3);
          CS.e.segment<3>(row) = angular_error;
          break;
        case InverseKinematicsConstraintSet::ConstraintTypeFull:
          CS.J.block(row, 0, 3, model.qdot_size) = CS.G.topRows(3);
          CS.e.segment<3>(row) = angular_error;
          CS.J.block(row + 3, 0, 3, model.qdot_size) = CS.G.bottomRows(3);
          CS.e.segment<3>(row + 3) = pos_error;
          break;
        case InverseKinematicsConstraintSet::ConstraintTypePositionXY:
          CS.J.block(row, 0, 2, model.qdot_size) = CS.G.block(3, 0, 2, model.qdot_size);
          CS.e.segment<2>(row) = pos_error.head<2>();
          break;
        case InverseKinematicsConstraintSet::ConstraintTypePositionZ:
          CS.J.row(row) = CS.G.row(5);
          CS.e[row] = pos_error[2];
          break;
        default:
          break;
      }
    }
    CS.error_norm = CS.e.norm();
    if (CS.error_norm < CS.step_tol) return true;
    // Levenberg-Marquardt step with error-dependent damping.
    const VectorNd JTe = CS.J.transpose() * CS.e;
    MatrixNd A = CS.J.transpose() * CS.J;
    for (unsigned int i = 0; i < model.qdot_size; ++i)
      A(i, i) += 0.5 * JTe[i] * JTe[i] + CS.lambda;
    const VectorNd delta_theta = A.colPivHouseholderQr().solve(JTe);
    Qres = Internal::integrateJointStep(model, Qres, delta_theta);
    CS.delta_q_norm = delta_theta.norm();
    if (CS.delta_q_norm < CS.step_tol) return true;
  }
  return false;
}

}  // namespace RigidBodyDynamics
