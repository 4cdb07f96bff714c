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

/// The problem's values and derivatives at one point.
struct Evaluation {
  double f = 0.;
  VectorNd gradient, g, jacobian;
};
Evaluation evaluateAt(NlpProblem& problem, const VectorNd& x);

/// The variable and row bounds of a problem.
struct Bounds {
  VectorNd x_lower, x_upper, g_lower, g_upper;
};
Bounds boundsOf(NlpProblem& problem);

/// Max violation of the bounds at x and of the rows at their values g.
double violation(const Bounds& b, const VectorNd& x, const VectorNd& g);

/// kktResidual(problem, x, lambda) on the evaluation e at x (no new evaluation).
double kktResidual(NlpProblem& problem, const Bounds& b, const VectorNd& x, const Evaluation& e,
                   VectorNd& lambda);

/// The same at given multipliers (kktResidual(problem, x, lambda, z)), on the evaluation e at x.
double kktResidual(NlpProblem& problem, const Bounds& b, const VectorNd& x, const Evaluation& e,
                   const VectorNd& lambda, const VectorNd& z);

/// violation <= options.constraint_tolerance and kkt_residual <= options.tolerance.
bool meetsTolerances(const SolverOptions& options, double violation, double kkt_residual);

/// Our convergence test at x: violation <= constraint_tolerance and the KKT
/// residual with least-squares multipliers <= tolerance, on the evaluation e at x.
struct ConvergenceCheck {
  double violation = 0., kkt_residual = 0.;
  VectorNd multipliers;
  bool passed = false;
};
ConvergenceCheck checkConvergence(NlpProblem& problem, const SolverOptions& options,
                                  const Bounds& b, const VectorNd& x, const Evaluation& e);

/// Objective, violation, KKT residual and multipliers of result.x; sets converged.
void finishResult(NlpProblem& problem, const SolverOptions& options, SolverResult& result);

}  // namespace detail
}  // namespace ocp
}  // namespace sinew

#endif
