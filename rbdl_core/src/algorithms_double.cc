// Sinew: explicit instantiation of the templated algorithms for double.
// This is the one unit that compiles the heavy template code, so users and
// the rest of the library do not pay for it.
#include "rbdl/tpl/DynamicsTpl.h"
#include "instruction_set_dispatch.h"
#include "rbdl/tpl/KinematicsTpl.h"

namespace RigidBodyDynamics {

template struct DataTpl<double>;
template void jcalc<double>(const Model&, DataTpl<double>&, unsigned int, const Math::VectorNd&,
                            const Math::VectorNd&);
template void jcalc_X_lambda_S<double>(const Model&, DataTpl<double>&, unsigned int,
                                       const Math::VectorNd&);
SINEW_KINEMATICS_INSTANTIATE(, double)
SINEW_DYNAMICS_INSTANTIATE(, double)

namespace Internal {

using Math::MatrixNd;
using Math::SpatialVector;
using Math::VectorNd;

// The double forms the public templates call (rbdl/tpl/DynamicsTpl.h), each
// on the selected instruction set.
void inverseDynamics(const Model& model, Data& data, const VectorNd& Q, const VectorNd& QDot,
                     const VectorNd& QDDot, VectorNd& Tau,
                     const std::vector<SpatialVector>* f_ext) {
  dispatch<&inverseDynamics<double> >(model, data, Q, QDot, QDDot, Tau, f_ext);
}

void nonlinearEffects(const Model& model, Data& data, const VectorNd& Q, const VectorNd& QDot,
                      VectorNd& Tau, const std::vector<SpatialVector>* f_ext) {
  dispatch<&nonlinearEffects<double> >(model, data, Q, QDot, Tau, f_ext);
}

void compositeRigidBodyAlgorithm(const Model& model, Data& data, const VectorNd& Q, MatrixNd& H,
                                 bool update_kinematics) {
  dispatch<&compositeRigidBodyAlgorithm<double> >(model, data, Q, H, update_kinematics);
}

void forwardDynamicsUnchecked(const Model& model, Data& data, const VectorNd& Q,
                              const VectorNd& QDot, const VectorNd& Tau, VectorNd& QDDot,
                              const std::vector<SpatialVector>* f_ext) {
  dispatch<&forwardDynamicsUnchecked<double> >(model, data, Q, QDot, Tau, QDDot, f_ext);
}

void forwardDynamics(const Model& model, Data& data, const VectorNd& Q, const VectorNd& QDot,
                     const VectorNd& Tau, VectorNd& QDDot,
                     const std::vector<SpatialVector>* f_ext) {
  dispatch<&forwardDynamics<double> >(model, data, Q, QDot, Tau, QDDot, f_ext);
}

void calcMInvTimesTau(const Model& model, Data& data, const VectorNd& Q, const VectorNd& Tau,
                      VectorNd& QDDot, bool update_kinematics) {
  dispatch<&calcMInvTimesTau<double> >(model, data, Q, Tau, QDDot, update_kinematics);
}

void throwCustomJointNeedsModelData(const Model& model, unsigned int i) {
  throw Errors::RBDLMissingImplementationError(
      "custom joint of body '" + model.GetBodyName(i) +
      "': custom joints write into the Model (RBDL's CustomJoint contract) and can only be "
      "evaluated with the RBDL-style functions on the Model's own state");
}

void throwDataMismatch(const char* function, const Model& model, std::uint64_t data_revision,
                       std::size_t data_bodies) {
  std::ostringstream msg;
  msg << function << ": expected a Data made for this model (" << model.mBodies.size()
      << " bodies, " << model.qdot_size << " DoF), got ";
  if (data_revision == 0)
    msg << "a Data that was never sized (default-constructed)";
  else if (data_bodies != model.mBodies.size())
    msg << "a Data sized for " << data_bodies << " bodies";
  else
    msg << "a Data made for another model or for this model before it changed";
  msg << "; construct it as Data(model), or call data.resize(model) after the model changes";
  throw Errors::RBDLDataMismatchError(msg.str());
}

void throwSizeMismatch(const char* function, const char* argument, long actual_rows,
                       long actual_cols, long expected_rows, long expected_cols,
                       const char* expected_what) {
  std::ostringstream msg;
  msg << function << ": argument " << argument << " has size " << actual_rows;
  if (expected_cols != 1 || actual_cols != 1) msg << " x " << actual_cols;
  msg << ", expected " << expected_rows;
  if (expected_cols != 1 || actual_cols != 1) msg << " x " << expected_cols;
  msg << " (" << expected_what << ")";
  throw Errors::RBDLSizeMismatchError(msg.str());
}

void throwNonFinite(const char* function, const char* argument, long index, double value) {
  std::ostringstream msg;
  msg << function << ": argument " << argument << "[" << index << "] is " << value
      << ", expected a finite number";
  throw Errors::RBDLInvalidParameterError(msg.str());
}

void throwNonFiniteResult(const char* function, const char* result, long index, double value) {
  std::ostringstream msg;
  msg << function << ": the result " << result << "[" << index << "] is " << value
      << ": the arguments are finite but so large that the computation overflows; expected "
         "magnitudes a double can multiply (e.g. QDot well below 1e150)";
  throw Errors::RBDLInvalidParameterError(msg.str());
}

void throwInvalidBodyId(const char* function, const Model& model, unsigned int body_id) {
  std::ostringstream msg;
  msg << function << ": body id " << body_id << " is not a body of the model (movable ids 1.."
      << model.mBodies.size() - 1;
  if (model.mFixedBodies.empty())
    msg << ", no fixed bodies)";
  else
    msg << ", fixed ids " << model.fixed_body_discriminator << ".."
        << model.fixed_body_discriminator + model.mFixedBodies.size() - 1 << ")";
  if (body_id == std::numeric_limits<unsigned int>::max())
    msg << "; this is the id GetBodyId returns for an unknown name";
  throw Errors::RBDLInvalidParameterError(msg.str());
}

void throwSingularJoint(const char* function, const Model& model, unsigned int body_id,
                        double value) {
  std::ostringstream msg;
  msg << function << ": the articulated inertia of joint " << body_id << " (body '"
      << model.GetBodyName(body_id) << "') about its motion subspace is " << value
      << ": a moving body without mass or inertia, and without massive descendants";
  throw Errors::RBDLInvalidParameterError(msg.str());
}

}  // namespace Internal
}  // namespace RigidBodyDynamics
