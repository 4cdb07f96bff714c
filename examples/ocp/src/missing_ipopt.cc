// Built without Ipopt: the back end reports that clearly.
#include "ocp/nlp.h"

#include <rbdl/rbdl_errors.h>

namespace sinew {
namespace ocp {
SolverResult solveWithIpopt(NlpProblem&, const SolverOptions&) {
  throw RigidBodyDynamics::Errors::RBDLMissingImplementationError(
      "this build of Sinew has no Ipopt back end (install coinor-libipopt-dev and reconfigure)");
}
}  // namespace ocp
}  // namespace sinew
