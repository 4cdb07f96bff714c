/// @file
/// Dynamics (RBDL 3.3 Dynamics.h). Joint-space quantities are in SI units
/// (N m or N per coordinate); f_ext holds one spatial force [moment; force]
/// per body (mBodies.size() entries), acting on that body, in base
/// coordinates at the base origin.
#ifndef RBDL_DYNAMICS_H
#define RBDL_DYNAMICS_H

#include <vector>

#include "rbdl/rbdl_math.h"
#include "rbdl/rbdl_mathutils.h"
#include "rbdl/Model.h"

namespace RigidBodyDynamics {

// ---------------------------------------------------------------- RBDL API

/// Recursive Newton-Euler algorithm: Tau = H(Q) QDDot + C(Q, QDot) - J^T f_ext.
RBDL_DLLAPI void InverseDynamics(Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                 const Math::VectorNd& QDDot, Math::VectorNd& Tau,
                                 std::vector<Math::SpatialVector>* f_ext = NULL);
/// Coriolis, centrifugal, gravity and external-force terms C(Q, QDot) (RNEA with QDDot = 0).
RBDL_DLLAPI void NonlinearEffects(Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                  Math::VectorNd& Tau,
                                  std::vector<Math::SpatialVector>* f_ext = NULL);
/// Composite rigid-body algorithm: joint-space inertia matrix H(Q). Writes
/// only the entries of coupled joints: zero H first.
RBDL_DLLAPI void CompositeRigidBodyAlgorithm(Model& model, const Math::VectorNd& Q,
                                             Math::MatrixNd& H, bool update_kinematics = true);
/// Articulated-body algorithm: QDDot = H^-1 (Tau - C).
RBDL_DLLAPI void ForwardDynamics(Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot,
                                 const Math::VectorNd& Tau, Math::VectorNd& QDDot,
                                 std::vector<Math::SpatialVector>* f_ext = NULL);
/// Forward dynamics by solving H QDDot = Tau - C with a dense solver. H and C,
/// when given, receive the inertia matrix and the bias forces.
RBDL_DLLAPI void ForwardDynamicsLagrangian(
    Model& model, const Math::VectorNd& Q, const Math::VectorNd& QDot, const Math::VectorNd& Tau,
    Math::VectorNd& QDDot, Math::LinearSolver linear_solver = Math::LinearSolverColPivHouseholderQR,
    std::vector<Math::SpatialVector>* f_ext = NULL, Math::MatrixNd* H = NULL,
    Math::VectorNd* C = NULL);
/// QDDot = H(Q)^-1 Tau in O(n), without forming H.
RBDL_DLLAPI void CalcMInvTimesTau(Model& model, const Math::VectorNd& Q, const Math::VectorNd& Tau,
                                  Math::VectorNd& QDDot, bool update_kinematics = true);

// ------------------------------------------------- thread-safe Data forms
// Same arguments, frames and units as the RBDL forms above; they write only
// into `data` (and the outputs), allocate nothing, and any scalar T works
// through rbdl/tpl/DynamicsTpl.h.

/// Data form of InverseDynamics (RNEA): Tau = H QDDot + C - J^T f_ext.
template <typename T>
void InverseDynamics(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                     const Math::VectorNTpl<T>& QDot, const Math::VectorNTpl<T>& QDDot,
                     Math::VectorNTpl<T>& Tau,
                     const std::vector<Math::SpatialVectorTpl<T> >* f_ext = nullptr);
/// Data form of NonlinearEffects: Tau = C(Q, QDot) - J^T f_ext.
template <typename T>
void NonlinearEffects(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                      const Math::VectorNTpl<T>& QDot, Math::VectorNTpl<T>& Tau,
                      const std::vector<Math::SpatialVectorTpl<T> >* f_ext = nullptr);
/// Data form of the CRBA: joint-space inertia matrix H(Q); writes only the
/// entries of coupled joints (zero H first).
template <typename T>
void CompositeRigidBodyAlgorithm(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                                 Math::MatrixNTpl<T>& H, bool update_kinematics = true);
/// Data form of ForwardDynamics (ABA): QDDot = H^-1 (Tau - C + J^T f_ext).
template <typename T>
void ForwardDynamics(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                     const Math::VectorNTpl<T>& QDot, const Math::VectorNTpl<T>& Tau,
                     Math::VectorNTpl<T>& QDDot,
                     const std::vector<Math::SpatialVectorTpl<T> >* f_ext = nullptr);
/// Data form of CalcMInvTimesTau: QDDot = H(Q)^-1 Tau.
template <typename T>
void CalcMInvTimesTau(const Model& model, DataTpl<T>& data, const Math::VectorNTpl<T>& Q,
                      const Math::VectorNTpl<T>& Tau, Math::VectorNTpl<T>& QDDot,
                      bool update_kinematics = true);

/// @cond SINEW_INSTANTIATIONS
// The library instantiates the Data forms for double (see src/algorithms_double.cc).
#define SINEW_DYNAMICS_INSTANTIATE(EXTERN, T)                                                     \
  EXTERN template void InverseDynamics<T>(const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&,  \
                                          const Math::VectorNTpl<T>&, const Math::VectorNTpl<T>&, \
                                          Math::VectorNTpl<T>&,                                   \
                                          const std::vector<Math::SpatialVectorTpl<T> >*);        \
  EXTERN template void NonlinearEffects<T>(const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, \
                                           const Math::VectorNTpl<T>&, Math::VectorNTpl<T>&,      \
                                           const std::vector<Math::SpatialVectorTpl<T> >*);       \
  EXTERN template void CompositeRigidBodyAlgorithm<T>(                                            \
      const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, Math::MatrixNTpl<T>&, bool);         \
  EXTERN template void ForwardDynamics<T>(const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&,  \
                                          const Math::VectorNTpl<T>&, const Math::VectorNTpl<T>&, \
                                          Math::VectorNTpl<T>&,                                   \
                                          const std::vector<Math::SpatialVectorTpl<T> >*);        \
  EXTERN template void CalcMInvTimesTau<T>(const Model&, DataTpl<T>&, const Math::VectorNTpl<T>&, \
                                           const Math::VectorNTpl<T>&, Math::VectorNTpl<T>&,      \
                                           bool);

SINEW_DYNAMICS_INSTANTIATE(extern, double)
/// @endcond

/// ForwardDynamicsLagrangian on a Data (double only; the dense solvers allocate).
RBDL_DLLAPI void ForwardDynamicsLagrangian(const Model& model, Data& data, const Math::VectorNd& Q,
                                           const Math::VectorNd& QDot, const Math::VectorNd& Tau,
                                           Math::VectorNd& QDDot, Math::LinearSolver linear_solver,
                                           const std::vector<Math::SpatialVector>* f_ext,
                                           Math::MatrixNd* H, Math::VectorNd* C);

}  // namespace RigidBodyDynamics

#endif
