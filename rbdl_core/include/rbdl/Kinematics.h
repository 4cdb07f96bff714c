/// @file
/// Kinematics (RBDL 3.3 Kinematics.h).
///
/// Each function exists in RBDL's form f(Model&, ...), which uses and updates
/// the Model's own state, and in the thread-safe form f(const Model&,
/// DataTpl<T>&, ...), which writes only into the Data. Points are in metres;
/// "base coordinates" are the root frame; body_id may name a fixed body.
/// The frames of the Jacobians are listed in @ref conventions.
#ifndef RBDL_KINEMATICS_H
#define RBDL_KINEMATICS_H

#include <vector>

#include "rbdl/rbdl_math.h"
#include "rbdl/Model.h"

namespace RigidBodyDynamics {

// ---------------------------------------------------------------- RBDL API

/// Updates X_lambda, X_base, v, c and a (true accelerations, a[0] = 0) for
/// the given state.
RBDL_DLLAPI void UpdateKinematics(Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                  const Math::VectorNd& QDDot);
/// As UpdateKinematics, for the levels whose pointer is not NULL (position,
/// velocity, acceleration). QDot needs Q; QDDot alone reuses the position and
/// velocity state of the last update.
RBDL_DLLAPI void UpdateKinematicsCustom(Model& model, const Math::VectorNd* Q,
                                        const Math::VectorNd* QDot, const Math::VectorNd* QDDot);
/// Sinew addition: UpdateKinematicsCustom of the movable bodies with ids from
/// first_body to mBodies.size() - 1; the others keep the state of the last update.
/// This equals the full update when Q, QDot and QDDot differ from those of
/// the last update only in coordinates of joints of bodies >= first_body
/// (a body's descendants have larger ids): finite differences of kinematic
/// quantities use it to recompute one subtree per perturbed coordinate.
/// Throws RBDLInvalidParameterError unless 1 <= first_body < mBodies.size().
RBDL_DLLAPI void UpdateKinematicsFromBody(Model& model, unsigned int first_body,
                                          const Math::VectorNd* Q, const Math::VectorNd* QDot,
                                          const Math::VectorNd* QDDot);
/// Base coordinates of a point given in body coordinates.
RBDL_DLLAPI Math::Vector3d CalcBodyToBaseCoordinates(Model& model, const Math::VectorNd& Q,
                                                     unsigned int body_id,
                                                     const Math::Vector3d& body_point_position,
                                                     bool update_kinematics = true);
/// Body coordinates of a point given in base coordinates.
RBDL_DLLAPI Math::Vector3d CalcBaseToBodyCoordinates(Model& model, const Math::VectorNd& Q,
                                                     unsigned int body_id,
                                                     const Math::Vector3d& base_point_position,
                                                     bool update_kinematics = true);
/// Rotation E from base to body coordinates (v_body = E v_base).
RBDL_DLLAPI Math::Matrix3d CalcBodyWorldOrientation(Model& model, const Math::VectorNd& Q,
                                                    const unsigned int body_id,
                                                    bool update_kinematics = true);
/// 3 x qdot_size Jacobian of the base-coordinate position of a body point.
/// Writes only the columns of the joints that move the body: zero G first.
RBDL_DLLAPI void CalcPointJacobian(Model& model, const Math::VectorNd& Q, unsigned int body_id,
                                   const Math::Vector3d& point_position, Math::MatrixNd& G,
                                   bool update_kinematics = true);
/// 6 x qdot_size Jacobian [angular; linear] of a body point, base orientation.
/// Writes only the supporting columns: zero G first.
RBDL_DLLAPI void CalcPointJacobian6D(Model& model, const Math::VectorNd& Q, unsigned int body_id,
                                     const Math::Vector3d& point_position, Math::MatrixNd& G,
                                     bool update_kinematics = true);
/// 6 x qdot_size Jacobian of the body's spatial velocity in body coordinates.
/// Writes only the supporting columns: zero G first.
RBDL_DLLAPI void CalcBodySpatialJacobian(Model& model, const Math::VectorNd& Q,
                                         unsigned int body_id, Math::MatrixNd& G,
                                         bool update_kinematics = true);
/// Linear velocity (m/s, base coordinates) of a body point.
RBDL_DLLAPI Math::Vector3d CalcPointVelocity(Model& model, const Math::VectorNd& Q,
                                             const Math::VectorNd& QDot, unsigned int body_id,
                                             const Math::Vector3d& point_position,
                                             bool update_kinematics = true);
/// [angular velocity; linear velocity] of a body point in base coordinates.
RBDL_DLLAPI Math::SpatialVector CalcPointVelocity6D(Model& model, const Math::VectorNd& Q,
                                                    const Math::VectorNd& QDot,
                                                    unsigned int body_id,
                                                    const Math::Vector3d& point_position,
                                                    bool update_kinematics = true);
/// Classical linear acceleration (m/s^2, base coordinates) of a body point.
RBDL_DLLAPI Math::Vector3d CalcPointAcceleration(Model& model, const Math::VectorNd& Q,
                                                 const Math::VectorNd& QDot,
                                                 const Math::VectorNd& QDDot, unsigned int body_id,
                                                 const Math::Vector3d& point_position,
                                                 bool update_kinematics = true);
/// [angular acceleration; classical linear acceleration] of a body point, base coordinates.
RBDL_DLLAPI Math::SpatialVector CalcPointAcceleration6D(
    Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot, const Math::VectorNd& QDDot,
    unsigned int body_id, const Math::Vector3d& point_position, bool update_kinematics = true);

/// Damped least-squares inverse kinematics for point targets (base
/// coordinates). Returns true when the step or the error fell below step_tol.
RBDL_DLLAPI bool InverseKinematics(Model& model, const Math::VectorNd& Qinit,
                                   const std::vector<unsigned int>& body_id,
                                   const std::vector<Math::Vector3d>& body_point,
                                   const std::vector<Math::Vector3d>& target_pos,
                                   Math::VectorNd& Qres, double step_tol = 1.0e-12,
                                   double lambda = 0.01, unsigned int max_iter = 50);

/// Angular velocity-like vector (axis * angle) of a rotation matrix.
RBDL_DLLAPI Math::Vector3d CalcAngularVelocityfromMatrix(const Math::Matrix3d& RotMat);

/// A set of inverse-kinematics targets for InverseKinematics(model, Qinit, CS, Qres).
struct RBDL_DLLAPI InverseKinematicsConstraintSet {
  /// Kind of a target.
  enum ConstraintType {
    ConstraintTypePosition = 0,
    ConstraintTypeOrientation,
    ConstraintTypeFull,
    ConstraintTypePositionXY,
    ConstraintTypePositionZ,
    ConstraintTypePositionCoMXY
  };

  /// An empty set: lambda 1e-9, max_steps 300, step_tol and constraint_tol 1e-12.
  InverseKinematicsConstraintSet();

  Math::MatrixNd J;              ///< Jacobian of all constraints
  Math::MatrixNd G;              ///< temporary 6 x qdot_size point Jacobian
  Math::VectorNd e;              ///< constraint error
  unsigned int num_constraints;  ///< number of rows
  double lambda;                 ///< damping
  unsigned int num_steps;        ///< steps taken by the last solve
  unsigned int max_steps;        ///< at most this many steps
  /// The solve stops when the error norm or the step norm falls below it.
  double step_tol;
  /// RBDL's member; not read by InverseKinematics (which stops on step_tol).
  double constraint_tol;
  double error_norm;    ///< error norm after the last solve
  double delta_q_norm;  ///< norm of the last step

  std::vector<ConstraintType> constraint_type;  ///< kind of each target
  std::vector<unsigned int> body_ids;           ///< body of each target
  std::vector<Math::Vector3d> body_points;      ///< point of each target (m, body coordinates)
  /// Target position of each point (m, base coordinates).
  std::vector<Math::Vector3d> target_positions;
  /// Target base-to-body rotation of each orientation target.
  std::vector<Math::Matrix3d> target_orientations;
  std::vector<unsigned int> constraint_row_index;  ///< first row of each target in J and e

  /// Point of body body_id (body coordinates) at target_pos (base coordinates); 3 rows.
  unsigned int AddPointConstraint(unsigned int body_id, const Math::Vector3d& body_point,
                                  const Math::Vector3d& target_pos);
  /// Only the x and y coordinates of the point; 2 rows.
  unsigned int AddPointConstraintXY(unsigned int body_id, const Math::Vector3d& body_point,
                                    const Math::Vector3d& target_pos);
  /// Only the z coordinate of the point; 1 row.
  unsigned int AddPointConstraintZ(unsigned int body_id, const Math::Vector3d& body_point,
                                   const Math::Vector3d& target_pos);
  /// x and y of the model's centre of mass; 2 rows.
  unsigned int AddPointConstraintCoMXY(unsigned int body_id, const Math::Vector3d& target_pos);
  /// Orientation of body body_id: base-to-body rotation target_orientation; 3 rows.
  unsigned int AddOrientationConstraint(unsigned int body_id,
                                        const Math::Matrix3d& target_orientation);
  /// Orientation and point position; 6 rows.
  unsigned int AddFullConstraint(unsigned int body_id, const Math::Vector3d& body_point,
                                 const Math::Vector3d& target_pos,
                                 const Math::Matrix3d& target_orientation);
  /// Removes every constraint; returns the new number of constraints (0).
  unsigned int ClearConstraints();

 private:
  unsigned int addConstraint(ConstraintType type, unsigned int body_id,
                             const Math::Vector3d& body_point, const Math::Vector3d& target_pos,
                             const Math::Matrix3d& target_orientation, unsigned int rows);
};

/// Damped least-squares inverse kinematics for a constraint set. Returns
/// true on convergence (error norm below step_tol or a step below step_tol).
RBDL_DLLAPI bool InverseKinematics(Model& model, const Math::VectorNd& Qinit,
                                   InverseKinematicsConstraintSet& CS, Math::VectorNd& Qres);

// ------------------------------------------------- thread-safe Data forms
// Same arguments, frames and units as the RBDL forms above; they write only
// into `data`, and any scalar T works through rbdl/tpl/KinematicsTpl.h.

/// Data form of UpdateKinematics(Model&, ...): fills data.X_lambda, X_base, v, c, a.
template <typename T>
void UpdateKinematics(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                      const Math::VectorNTpl<T>& QDot, const Math::VectorNTpl<T>& QDDot);
/// Data form of UpdateKinematicsCustom: the levels whose pointer is not null.
template <typename T>
void UpdateKinematicsCustom(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>* Q,
                            const Math::VectorNTpl<T>* QDot, const Math::VectorNTpl<T>* QDDot);
/// Data form of UpdateKinematicsFromBody (Sinew addition).
template <typename T>
void UpdateKinematicsFromBody(const Model& model, DataTpl<T>& data, unsigned int first_body,
                              const Math::VectorNTpl<T>* Q, const Math::VectorNTpl<T>* QDot,
                              const Math::VectorNTpl<T>* QDDot);
/// Data form: base coordinates (m) of a point given in body coordinates.
template <typename T>
Math::Vector3Tpl<T> CalcBodyToBaseCoordinates(const Model& model, DataTpl<T>& data,
                                              const Math::VectorNTpl<T>& Q, unsigned int body_id,
                                              const Eigen::Matrix<T, 3, 1>& body_point_position,
                                              bool update_kinematics = true);
/// Data form: body coordinates (m) of a point given in base coordinates.
template <typename T>
Math::Vector3Tpl<T> CalcBaseToBodyCoordinates(const Model& model, DataTpl<T>& data,
                                              const Math::VectorNTpl<T>& Q, unsigned int body_id,
                                              const Eigen::Matrix<T, 3, 1>& base_point_position,
                                              bool update_kinematics = true);
/// Data form: rotation E from base to body coordinates (v_body = E v_base).
template <typename T>
Math::Matrix3Tpl<T> CalcBodyWorldOrientation(const Model& model, DataTpl<T>& data,
                                             const Math::VectorNTpl<T>& Q,
                                             const unsigned int body_id,
                                             bool update_kinematics = true);
/// Data form: 3 x qdot_size Jacobian of the base-coordinate linear velocity of
/// a body point; writes only the supporting columns (zero G first).
template <typename T>
void CalcPointJacobian(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                       unsigned int body_id, const Eigen::Matrix<T, 3, 1>& point_position,
                       Math::MatrixNTpl<T>& G, bool update_kinematics = true);
/// Data form: 6 x qdot_size Jacobian of [angular velocity; linear velocity
/// of the point], base coordinates; writes only the supporting columns.
template <typename T>
void CalcPointJacobian6D(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                         unsigned int body_id, const Eigen::Matrix<T, 3, 1>& point_position,
                         Math::MatrixNTpl<T>& G, bool update_kinematics = true);
/// Data form: 6 x qdot_size Jacobian of the body's spatial velocity in body
/// coordinates; writes only the supporting columns.
template <typename T>
void CalcBodySpatialJacobian(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                             unsigned int body_id, Math::MatrixNTpl<T>& G,
                             bool update_kinematics = true);
/// Data form: linear velocity (m/s, base coordinates) of a body point.
template <typename T>
Math::Vector3Tpl<T> CalcPointVelocity(const Model& model, DataTpl<T>& data,
                                      const Math::VectorNTpl<T>& Q, const Math::VectorNTpl<T>& QDot,
                                      unsigned int body_id,
                                      const Eigen::Matrix<T, 3, 1>& point_position,
                                      bool update_kinematics = true);
/// Data form: [angular velocity (rad/s); linear velocity (m/s)] of a body
/// point, base coordinates.
template <typename T>
Math::SpatialVectorTpl<T> CalcPointVelocity6D(const Model& model, DataTpl<T>& data,
                                              const Math::VectorNTpl<T>& Q,
                                              const Math::VectorNTpl<T>& QDot, unsigned int body_id,
                                              const Eigen::Matrix<T, 3, 1>& point_position,
                                              bool update_kinematics = true);
/// Data form: classical linear acceleration (m/s^2, base coordinates) of a body point.
template <typename T>
Math::Vector3Tpl<T> CalcPointAcceleration(const Model& model, DataTpl<T>& data,
                                          const Math::VectorNTpl<T>& Q,
                                          const Math::VectorNTpl<T>& QDot,
                                          const Math::VectorNTpl<T>& QDDot, unsigned int body_id,
                                          const Eigen::Matrix<T, 3, 1>& point_position,
                                          bool update_kinematics = true);
/// Data form: [angular acceleration; classical linear acceleration] of a
/// body point, base coordinates.
template <typename T>
Math::SpatialVectorTpl<T> CalcPointAcceleration6D(
    const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
    const Math::VectorNTpl<T>& QDot, const Math::VectorNTpl<T>& QDDot, unsigned int body_id,
    const Eigen::Matrix<T, 3, 1>& point_position, bool update_kinematics = true);

/// @cond SINEW_INSTANTIATIONS
// The library instantiates the Data forms for double (see src/algorithms_double.cc).
#define SINEW_KINEMATICS_INSTANTIATE(EXTERN, T)                                                    \
  EXTERN template void UpdateKinematics<T>(const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&,  \
                                           const Math::VectorNTpl<T>&,                             \
                                           const Math::VectorNTpl<T>&);                            \
  EXTERN template void UpdateKinematicsCustom<T>(                                                  \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>*, const Math::VectorNTpl<T>*,           \
      const Math::VectorNTpl<T>*);                                                                 \
  EXTERN template void UpdateKinematicsFromBody<T>(                                                \
      const Model&, DataTpl<T>&, unsigned int, const Math::VectorNTpl<T>*,                         \
      const Math::VectorNTpl<T>*, const Math::VectorNTpl<T>*);                                     \
  EXTERN template Math::Vector3Tpl<T> CalcBodyToBaseCoordinates<T>(                                \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, unsigned int,                         \
      const Eigen::Matrix<T, 3, 1>&, bool);                                                        \
  EXTERN template Math::Vector3Tpl<T> CalcBaseToBodyCoordinates<T>(                                \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, unsigned int,                         \
      const Eigen::Matrix<T, 3, 1>&, bool);                                                        \
  EXTERN template Math::Matrix3Tpl<T> CalcBodyWorldOrientation<T>(                                 \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, const unsigned int, bool);            \
  EXTERN template void CalcPointJacobian<T>(const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, \
                                            unsigned int, const Eigen::Matrix<T, 3, 1>&,           \
                                            Math::MatrixNTpl<T>&, bool);                           \
  EXTERN template void CalcPointJacobian6D<T>(                                                     \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, unsigned int,                         \
      const Eigen::Matrix<T, 3, 1>&, Math::MatrixNTpl<T>&, bool);                                  \
  EXTERN template void CalcBodySpatialJacobian<T>(const Model&, DataTpl<T>&,                       \
                                                  const Math::VectorNTpl<T>&, unsigned int,        \
                                                  Math::MatrixNTpl<T>&, bool);                     \
  EXTERN template Math::Vector3Tpl<T> CalcPointVelocity<T>(                                        \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, const Math::VectorNTpl<T>&,           \
      unsigned int, const Eigen::Matrix<T, 3, 1>&, bool);                                          \
  EXTERN template Math::SpatialVectorTpl<T> CalcPointVelocity6D<T>(                                \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, const Math::VectorNTpl<T>&,           \
      unsigned int, const Eigen::Matrix<T, 3, 1>&, bool);                                          \
  EXTERN template Math::Vector3Tpl<T> CalcPointAcceleration<T>(                                    \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, const Math::VectorNTpl<T>&,           \
      const Math::VectorNTpl<T>&, unsigned int, const Eigen::Matrix<T, 3, 1>&, bool);              \
  EXTERN template Math::SpatialVectorTpl<T> CalcPointAcceleration6D<T>(                            \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, const Math::VectorNTpl<T>&,           \
      const Math::VectorNTpl<T>&, unsigned int, const Eigen::Matrix<T, 3, 1>&, bool);

SINEW_KINEMATICS_INSTANTIATE(extern, double)
/// @endcond

}  // namespace RigidBodyDynamics

#endif
