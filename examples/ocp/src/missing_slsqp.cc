// Built without NLopt: the back end reports that clearly.
#include "ocp/nlp.h"

#include <rbdl/rbdl_errors.h>

namespace sinew {
namespace ocp {
SolverResult solveWithSlsqp(NlpProblem&, const SolverOptions&) {
  throw RigidBodyDynamics::Errors::RBDLMissingImplementationError(
      "this build of Sinew has no SLSQP back end (install libnlopt-dev and reconfigure)");
}
}  // namespace ocp
}  // namespace sinew
