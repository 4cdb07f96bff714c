// Sinew: RBDL-style dynamics functions (the Model's own state) and the
// Lagrangian forward dynamics.
#include "rbdl/Dynamics.h"

#include <sstream>

#include "rbdl/rbdl_errors.h"
#include "rbdl/tpl/Common.h"

namespace RigidBodyDynamics {

using namespace Math;

void InverseDynamics(Model& model, const VectorNd& Q, const VectorNd& QDot, const VectorNd& QDDot,
                     VectorNd& Tau, std::vector<SpatialVector>* f_ext) {
  InverseDynamics<double>(model, model.internalData(), Q, QDot, QDDot, Tau, f_ext);
}

void NonlinearEffects(Model& model, const VectorNd& Q, const VectorNd& QDot, VectorNd& Tau,
                      std::vector<SpatialVector>* f_ext) {
  NonlinearEffects<double>(model, model.internalData(), Q, QDot, Tau, f_ext);
}

void CompositeRigidBodyAlgorithm(Model& model, const VectorNd& Q, MatrixNd& H,
                                 bool update_kinematics) {
  CompositeRigidBodyAlgorithm<double>(model, model.internalData(), Q, H, update_kinematics);
}

void ForwardDynamics(Model& model, const VectorNd& Q, const VectorNd& QDot, const VectorNd& Tau,
                     VectorNd& QDDot, std::vector<SpatialVector>* f_ext) {
  ForwardDynamics<double>(model, model.internalData(), Q, QDot, Tau, QDDot, f_ext);
}

void CalcMInvTimesTau(Model& model, const VectorNd& Q, const VectorNd& Tau, VectorNd& QDDot,
                      bool update_kinematics) {
  CalcMInvTimesTau<double>(model, model.internalData(), Q, Tau, QDDot, update_kinematics);
}

void ForwardDynamicsLagrangian(const Model& model, Data& data, const VectorNd& Q,
                               const VectorNd& QDot, const VectorNd& Tau, VectorNd& QDDot,
                               LinearSolver linear_solver, const std::vector<SpatialVector>* f_ext,
                               MatrixNd* H, VectorNd* C) {
  Internal::checkData("ForwardDynamicsLagrangian", model, data);
  MatrixNd H_local;
  VectorNd C_local;
  MatrixNd& Hm = H ? *H : H_local;
  VectorNd& Cv = C ? *C : C_local;
  if (Hm.rows() != model.qdot_size || Hm.cols() != model.qdot_size)
    Hm.resize(model.qdot_size, model.qdot_size);
  if (Cv.size() != model.qdot_size) Cv.resize(model.qdot_size);
  Internal::checkQDot("ForwardDynamicsLagrangian", model, Tau, "Tau");
  Internal::checkVectorSize("ForwardDynamicsLagrangian", "QDDot", QDDot, model.qdot_size,
                            "model.qdot_size");
  Hm.setZero();
  NonlinearEffects<double>(model, data, Q, QDot, Cv, f_ext);
  CompositeRigidBodyAlgorithm<double>(model, data, Q, Hm, false);
  const VectorNd rhs = Tau - Cv;
  switch (linear_solver) {
    case LinearSolverPartialPivLU:
      QDDot = Hm.partialPivLu().solve(rhs);
      break;
    case LinearSolverColPivHouseholderQR:
      QDDot = Hm.colPivHouseholderQr().solve(rhs);
      break;
    case LinearSolverHouseholderQR:
      QDDot = Hm.householderQr().solve(rhs);
      break;
    case LinearSolverLLT:
      QDDot = Hm.llt().solve(rhs);
      break;
    default: {
      std::ostringstream msg;
      msg << "ForwardDynamicsLagrangian: invalid linear solver " << linear_solver;
      throw Errors::RBDLInvalidParameterError(msg.str());
    }
  }
}

void ForwardDynamicsLagrangian(Model& model, const VectorNd& Q, const VectorNd& QDot,
                               const VectorNd& Tau, VectorNd& QDDot, LinearSolver linear_solver,
                               std::vector<SpatialVector>* f_ext, MatrixNd* H, VectorNd* C) {
  ForwardDynamicsLagrangian(model, model.internalData(), Q, QDot, Tau, QDDot, linear_solver, f_ext,
                            H, C);
}

}  // namespace RigidBodyDynamics
