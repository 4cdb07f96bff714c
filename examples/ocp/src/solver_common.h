// Internal to the NLP back ends: Ctrl-C handling and the a-posteriori checks.
#ifndef SINEW_OCP_SOLVER_COMMON_H
#define SINEW_OCP_SOLVER_COMMON_H

#include "ocp/nlp.h"

namespace sinew {
namespace ocp {
namespace detail {

/// Installs the SIGINT handler (interruptRequested()) for the lifetime of a solve.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_)(int);
};

/// Objective, violation, KKT residual and multipliers of result.x; sets converged.
void finishResult(NlpProblem& problem, const SolverOptions& options, SolverResult& result);

}  // namespace detail
}  // namespace ocp
}  // namespace sinew

#endif
