/// @file
/// Sinew addition (not in RBDL 3.3): analytic first derivatives of the
/// recursive Newton-Euler algorithm (InverseDynamics) and of forward dynamics
/// (ForwardDynamics), in the style of Carpentier and Mansard, "Analytical
/// derivatives of rigid body dynamics algorithms" (RSS 2018), and of point
/// kinematics and point wrenches (the building blocks of the constraint
/// derivatives, CalcConstraintsDerivatives in rbdl/Constraints.h).
///
/// Units: tau in N m or N per coordinate, q in rad or m, qdot in rad/s or m/s.
/// For a spherical joint (quaternion in q) the columns "with respect to q" are
/// with respect to the rotation increment about the child body's x, y, z axes
/// (the tangent space, qdot_size columns), as Pinocchio's; every other joint
/// has the ordinary partial derivatives. Supported joints: every joint with a
/// constant motion subspace in the child frame (revolute, prismatic, 1-DoF,
/// the emulated 2- to 6-DoF joints, spherical, TranslationXYZ, the floating
/// base, helical joints whose translation is parallel to the rotation axis).
/// Euler-angle joints, helical joints with another translation (RBDL turns it
/// with the child frame) and custom joints raise RBDLMissingImplementationError.
#ifndef RBDL_DERIVATIVES_H
#define RBDL_DERIVATIVES_H

#include <vector>

#include "rbdl/rbdl_math.h"
#include "rbdl/Model.h"

namespace RigidBodyDynamics {

/// Derivatives of Tau = InverseDynamics(Q, QDot, QDDot, f_ext) with respect to
/// Q (dtau_dq) and QDot (dtau_dqdot), both qdot_size x qdot_size; f_ext (one
/// spatial force per body, base coordinates at the base origin) is held
/// constant in base coordinates. The derivative with respect to QDDot is the
/// joint-space inertia H (CompositeRigidBodyAlgorithm). The outputs are
/// resized if their size differs. Writes only into `data` and the outputs.
/// Throws RBDLSizeMismatchError on wrong sizes, RBDLInvalidParameterError on a
/// non-finite state and RBDLMissingImplementationError on an unsupported joint.
RBDL_DLLAPI void InverseDynamicsDerivatives(
    const Model& model, Data& data, const Math::VectorNd& Q, const Math::VectorNd& QDot,
    const Math::VectorNd& QDDot, Math::MatrixNd& dtau_dq, Math::MatrixNd& dtau_dqdot,
    const std::vector<Math::SpatialVector>* f_ext = nullptr);

/// InverseDynamicsDerivatives on the Model's own state (RBDL style).
RBDL_DLLAPI void InverseDynamicsDerivatives(
    Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot, const Math::VectorNd& QDDot,
    Math::MatrixNd& dtau_dq, Math::MatrixNd& dtau_dqdot,
    const std::vector<Math::SpatialVector>* f_ext = nullptr);

/// Forward dynamics QDDot = H^-1 (Tau - C + J^T f_ext) and its derivatives with
/// respect to Q, QDot and Tau (each qdot_size x qdot_size): from the KKT of
/// RNEA, dqddot/dx = -H^-1 dtau/dx at the solved QDDot, and dqddot/dtau = H^-1.
/// QDDot is written too (it may share storage with Tau). Same frames, units,
/// sizes and errors as InverseDynamicsDerivatives, and
/// Errors::RBDLInvalidParameterError naming the body of the first pivot when H
/// is not positive definite (a mass-less subtree).
RBDL_DLLAPI void ForwardDynamicsDerivatives(
    const Model& model, Data& data, const Math::VectorNd& Q, const Math::VectorNd& QDot,
    const Math::VectorNd& Tau, Math::VectorNd& QDDot, Math::MatrixNd& dqddot_dq,
    Math::MatrixNd& dqddot_dqdot, Math::MatrixNd& dqddot_dtau,
    const std::vector<Math::SpatialVector>* f_ext = nullptr);

/// ForwardDynamicsDerivatives on the Model's own state (RBDL style).
RBDL_DLLAPI void ForwardDynamicsDerivatives(
    Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot, const Math::VectorNd& Tau,
    Math::VectorNd& QDDot, Math::MatrixNd& dqddot_dq, Math::MatrixNd& dqddot_dqdot,
    Math::MatrixNd& dqddot_dtau, const std::vector<Math::SpatialVector>* f_ext = nullptr);

/// Derivatives of the base-coordinate linear velocity v_p and classical
/// linear acceleration a_p of a point fixed on a body (CalcPointVelocity and
/// CalcPointAcceleration at Q, QDot, QDDot; point in body coordinates, m) with
/// respect to Q and QDot, each 3 x qdot_size: dv_dq (1/s per unit of q), da_dq,
/// da_dqdot. The other two follow without work: dv_p/dQDot = da_p/dQDDot = the
/// point Jacobian (CalcPointJacobian). body_id may be a fixed body. Same joints,
/// sizes and errors as InverseDynamicsDerivatives; outputs resized as needed.
/// With update_kinematics false, `data` must hold the kinematics of Q, QDot
/// and QDDot (UpdateKinematics) already.
RBDL_DLLAPI void CalcPointAccelerationDerivatives(
    const Model& model, Data& data, const Math::VectorNd& Q, const Math::VectorNd& QDot,
    const Math::VectorNd& QDDot, unsigned int body_id, const Math::Vector3d& point_position,
    Math::MatrixNd& dv_dq, Math::MatrixNd& da_dq, Math::MatrixNd& da_dqdot,
    bool update_kinematics = true);

/// The same for the 6D point velocity [w; v_p] and classical acceleration
/// [alpha; a_p] of CalcPointVelocity6D and CalcPointAcceleration6D (angular
/// rows first, base coordinates): each output 6 x qdot_size. Their QDot and
/// QDDot derivatives are CalcPointJacobian6D.
RBDL_DLLAPI void CalcPointAcceleration6DDerivatives(
    const Model& model, Data& data, const Math::VectorNd& Q, const Math::VectorNd& QDot,
    const Math::VectorNd& QDDot, unsigned int body_id, const Math::Vector3d& point_position,
    Math::MatrixNd& dv_dq, Math::MatrixNd& da_dq, Math::MatrixNd& da_dqdot,
    bool update_kinematics = true);

/// Derivative with respect to Q (qdot_size x qdot_size) of the generalised
/// force tau = J6(Q)^T W of a wrench W = [moment (N m); force (N)] in base
/// coordinates acting at a point fixed on a body (point in body coordinates,
/// m; the moment is about the point), with J6 = CalcPointJacobian6D. dW_dq
/// (6 x qdot_size) is W's own dependence on Q, e.g. a force along an axis that
/// turns with a body; nullptr when W is constant in base coordinates. This is
/// the constraint-force term G^T lambda of a contact or loop constraint.
/// Same joints and errors as InverseDynamicsDerivatives; RBDLSizeMismatchError
/// names a dW_dq of the wrong size, RBDLInvalidParameterError a non-finite W.
/// With update_kinematics false, `data` must hold the positions of Q.
RBDL_DLLAPI void CalcPointJacobian6DTransposeDerivative(
    const Model& model, Data& data, const Math::VectorNd& Q, unsigned int body_id,
    const Math::Vector3d& point_position, const Math::SpatialVector& W, const Math::MatrixNd* dW_dq,
    Math::MatrixNd& dtau_dq, bool update_kinematics = true);

}  // namespace RigidBodyDynamics

#endif
