// A nonlinear program with bounds and sparse constraint Jacobian, and the two
// solver back ends of the optimal-control module: Ipopt (sparse, interior
// point) and NLopt's SLSQP (dense SQP). Both report progress every iteration,
// honour an iteration and a time limit, stop cleanly on Ctrl-C keeping the
// best iterate, and re-check feasibility and optimality themselves.
#ifndef SINEW_OCP_NLP_H
#define SINEW_OCP_NLP_H

#include <rbdl/rbdl_math.h>

#include <functional>
#include <string>
#include <vector>

namespace sinew {
namespace ocp {

using RigidBodyDynamics::Math::MatrixNd;
using RigidBodyDynamics::Math::VectorNd;

/// min f(x) subject to x_lower <= x <= x_upper and g_lower <= g(x) <= g_upper
/// (equality rows have g_lower == g_upper).
class NlpProblem {
 public:
  virtual ~NlpProblem() = default;
  virtual int variableCount() const = 0;
  virtual int constraintCount() const = 0;
  virtual void bounds(VectorNd& x_lower, VectorNd& x_upper, VectorNd& g_lower,
                      VectorNd& g_upper) const = 0;
  virtual VectorNd initialPoint() const = 0;
  /// Row and column of each structurally non-zero Jacobian entry (fixed).
  virtual void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const = 0;
  /// Objective, its gradient, the constraints and the Jacobian entries (in the
  /// order of jacobianStructure) at x: one call evaluates everything.
  virtual void evaluate(const VectorNd& x, double& f, VectorNd& gradient, VectorNd& g,
                        VectorNd& jacobian) = 0;
  /// Objective and constraints only (for line-search trial points); the
  /// default calls evaluate and drops the derivatives.
  virtual void evaluateValues(const VectorNd& x, double& f, VectorNd& g);
};

/// What the solver reports after every iteration.
struct IterationInfo {
  int iteration;
  double objective;
  double constraint_violation;  ///< max over rows and bounds
  double step;                  ///< norm of the last step (Ipopt: inf-norm of the primal step)
  double seconds;               ///< wall time since the start of the solve
};

struct SolverOptions {
  int max_iterations = 1000;
  double max_seconds = 3600.;
  double tolerance = 1e-5;             ///< KKT tolerance (Ipopt tol; SLSQP ftol/xtol derived)
  double constraint_tolerance = 1e-6;  ///< feasibility required for "converged"
  /// Called after every iteration; null prints nothing.
  std::function<void(const IterationInfo&)> progress;
  int ipopt_print_level = 0;  ///< Ipopt's own output (0 = silent; our progress line instead)
  /// The initial point is (near) a solution: Ipopt keeps it instead of pushing
  /// it 1 % into its bounds, and starts with a small barrier parameter
  /// (bound_push and bound_frac 1e-9, mu_init 1e-6).
  bool warm_start = false;
};

struct SolverResult {
  bool converged = false;       ///< feasible and KKT residual within tolerance (re-checked)
  bool interrupted = false;     ///< Ctrl-C, time or iteration limit
  std::string solver, message;  ///< back end and its own status text
  int iterations = 0;
  int evaluations = 0;
  double seconds = 0.;
  VectorNd x;  ///< final (or best feasible) iterate
  double objective = 0.;
  double max_constraint_violation = 0.;
  double kkt_residual = 0.;         ///< first-order residual at x, re-checked (see kktResidual)
  VectorNd constraint_multipliers;  ///< the multipliers of that check
  /// The back end's own multipliers, when it reports them (Ipopt): rows and
  /// bounds (z = z_upper - z_lower), in the convention grad f + J^T lambda + z = 0.
  VectorNd solver_constraint_multipliers, solver_bound_multipliers;
};

/// Solves with Ipopt (MUMPS, limited-memory Hessian).
SolverResult solveWithIpopt(NlpProblem& problem, const SolverOptions& options);
/// Solves with NLopt LD_SLSQP (dense).
SolverResult solveWithSlsqp(NlpProblem& problem, const SolverOptions& options);
/// "ipopt" or "slsqp"; throws RBDLInvalidParameterError naming the valid names.
SolverResult solve(const std::string& solver, NlpProblem& problem, const SolverOptions& options);

/// Max violation of the bounds and constraint rows at x.
double constraintViolation(NlpProblem& problem, const VectorNd& x);

/// The first-order optimality residual at x with least-squares multipliers:
/// min over (lambda, bound multipliers) of the inf-norm of grad f + J^T lambda
/// - z, with z only on variables at (within 1e-8 of) a bound and lambda only
/// on equality rows and active inequality rows, relative to max(1, |grad f|).
/// Writes lambda.
double kktResidual(NlpProblem& problem, const VectorNd& x, VectorNd& lambda);

/// The first-order residual at x with given multipliers (lambda for the rows,
/// z for the bounds): the larger of the stationarity |grad f + J^T lambda + z|
/// and the complementarity |lambda_i| dist_i (dist_i the distance of an
/// inequality row or a variable to its nearer finite bound), relative to
/// max(1, |grad f|), all inf-norms, evaluated by us at x.
double kktResidual(NlpProblem& problem, const VectorNd& x, const VectorNd& lambda,
                   const VectorNd& z);

/// Set by the SIGINT handler the solvers install while they run.
bool interruptRequested();

}  // namespace ocp
}  // namespace sinew

#endif
