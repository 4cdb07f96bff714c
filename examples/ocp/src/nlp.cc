// Shared parts of the NLP back ends: the a-posteriori checks, Ctrl-C, dispatch.
#include "solver_common.h"

#include <rbdl/rbdl_errors.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <limits>
#include <sstream>

namespace sinew {
namespace ocp {

void NlpProblem::evaluateValues(const VectorNd& x, double& f, VectorNd& g) {
  VectorNd gradient, jacobian;
  evaluate(x, f, gradient, g, jacobian);
}

namespace {
volatile std::sig_atomic_t interrupt_flag = 0;
void onInterrupt(int) {
  interrupt_flag = 1;
}
}  // namespace

bool interruptRequested() {
  return interrupt_flag != 0;
}

namespace detail {
InterruptGuard::InterruptGuard() {
  interrupt_flag = 0;
  previous_ = std::signal(SIGINT, onInterrupt);
}
InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_);
}
}  // namespace detail

namespace detail {

Evaluation evaluateAt(NlpProblem& problem, const VectorNd& x) {
  Evaluation e;
  problem.evaluate(x, e.f, e.gradient, e.g, e.jacobian);
  return e;
}

Bounds boundsOf(NlpProblem& problem) {
  Bounds b;
  problem.bounds(b.x_lower, b.x_upper, b.g_lower, b.g_upper);
  return b;
}

double violation(const Bounds& b, const VectorNd& x, const VectorNd& g) {
  double v = 0.;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    v = std::max({v, b.x_lower[i] - x[i], x[i] - b.x_upper[i]});
  for (Eigen::Index i = 0; i < g.size(); ++i)
    v = std::max({v, b.g_lower[i] - g[i], g[i] - b.g_upper[i]});
  return v;
}

double kktResidual(NlpProblem& problem, const Bounds& b, const VectorNd& x, const Evaluation& e,
                   VectorNd& lambda) {
  std::vector<int> rows, cols;
  problem.jacobianStructure(rows, cols);
  const int n = problem.variableCount(), m = problem.constraintCount();
  constexpr double kActive = 1e-6;
  std::vector<int> free_vars, active_rows;
  for (int i = 0; i < n; ++i)
    if (x[i] > b.x_lower[i] + 1e-8 && x[i] < b.x_upper[i] - 1e-8) free_vars.push_back(i);
  for (int r = 0; r < m; ++r)
    if (b.g_lower[r] == b.g_upper[r] || e.g[r] <= b.g_lower[r] + kActive ||
        e.g[r] >= b.g_upper[r] - kActive)
      active_rows.push_back(r);
  std::vector<int> var_pos(n, -1), row_pos(m, -1);
  for (size_t k = 0; k < free_vars.size(); ++k)
    var_pos[free_vars[k]] = static_cast<int>(k);
  for (size_t k = 0; k < active_rows.size(); ++k)
    row_pos[active_rows[k]] = static_cast<int>(k);
  // Stationarity on the free variables: grad_F + (J_A)^T_F lambda_A = 0.
  MatrixNd JT = MatrixNd::Zero(static_cast<Eigen::Index>(free_vars.size()),
                               static_cast<Eigen::Index>(active_rows.size()));
  for (size_t k = 0; k < rows.size(); ++k)
    if (var_pos[cols[k]] >= 0 && row_pos[rows[k]] >= 0)
      JT(var_pos[cols[k]], row_pos[rows[k]]) += e.jacobian[static_cast<Eigen::Index>(k)];
  VectorNd grad(static_cast<Eigen::Index>(free_vars.size()));
  for (size_t k = 0; k < free_vars.size(); ++k)
    grad[k] = e.gradient[free_vars[k]];
  lambda = VectorNd::Zero(m);
  if (free_vars.empty()) return 0.;
  double residual = grad.cwiseAbs().maxCoeff();
  if (!active_rows.empty()) {
    const VectorNd active = JT.colPivHouseholderQr().solve(-grad);
    for (size_t k = 0; k < active_rows.size(); ++k)
      lambda[active_rows[k]] = active[k];
    residual = (grad + JT * active).cwiseAbs().maxCoeff();
  }
  return residual / std::max(1., e.gradient.cwiseAbs().maxCoeff());
}

bool meetsTolerances(const SolverOptions& options, double violation, double kkt_residual) {
  return violation <= options.constraint_tolerance && kkt_residual <= options.tolerance;
}

ConvergenceCheck checkConvergence(NlpProblem& problem, const SolverOptions& options,
                                  const Bounds& b, const VectorNd& x, const Evaluation& e) {
  ConvergenceCheck c;
  c.violation = violation(b, x, e.g);
  c.kkt_residual = kktResidual(problem, b, x, e, c.multipliers);
  c.passed = meetsTolerances(options, c.violation, c.kkt_residual);
  return c;
}

}  // namespace detail

double constraintViolation(NlpProblem& problem, const VectorNd& x) {
  return detail::violation(detail::boundsOf(problem), x, detail::evaluateAt(problem, x).g);
}

double kktResidual(NlpProblem& problem, const VectorNd& x, VectorNd& lambda) {
  return detail::kktResidual(problem, detail::boundsOf(problem), x, detail::evaluateAt(problem, x),
                             lambda);
}

double kktResidual(NlpProblem& problem, const VectorNd& x, const VectorNd& lambda,
                   const VectorNd& z) {
  const int n = problem.variableCount(), m = problem.constraintCount();
  if (x.size() != n || lambda.size() != m || z.size() != n) {
    std::ostringstream msg;
    msg << "kktResidual: expected x and z of size " << n << " and lambda of size " << m << ", got "
        << x.size() << ", " << z.size() << " and " << lambda.size();
    throw RigidBodyDynamics::Errors::RBDLSizeMismatchError(msg.str());
  }
  return detail::kktResidual(problem, detail::boundsOf(problem), x, detail::evaluateAt(problem, x),
                             lambda, z);
}

namespace detail {
double kktResidual(NlpProblem& problem, const Bounds& b, const VectorNd& x, const Evaluation& e,
                   const VectorNd& lambda, const VectorNd& z) {
  const int n = problem.variableCount(), m = problem.constraintCount();
  std::vector<int> rows, cols;
  problem.jacobianStructure(rows, cols);
  VectorNd stationarity = e.gradient + z;
  for (size_t k = 0; k < rows.size(); ++k)
    stationarity[cols[k]] += e.jacobian[static_cast<Eigen::Index>(k)] * lambda[rows[k]];
  const auto distance = [](double v, double lo, double hi) {
    double d = std::numeric_limits<double>::infinity();
    if (lo > -1e19) d = std::min(d, std::fabs(v - lo));
    if (hi < 1e19) d = std::min(d, std::fabs(hi - v));
    return std::isfinite(d) ? d : 0.;
  };
  double complementarity = 0.;
  for (int r = 0; r < m; ++r)
    if (b.g_lower[r] != b.g_upper[r])
      complementarity = std::max(
          complementarity, std::fabs(lambda[r]) * distance(e.g[r], b.g_lower[r], b.g_upper[r]));
  for (int i = 0; i < n; ++i)
    complementarity =
        std::max(complementarity, std::fabs(z[i]) * distance(x[i], b.x_lower[i], b.x_upper[i]));
  return std::max(stationarity.cwiseAbs().maxCoeff(), complementarity) /
         std::max(1., e.gradient.cwiseAbs().maxCoeff());
}
}  // namespace detail

SolverResult solve(const std::string& solver, NlpProblem& problem, const SolverOptions& options) {
  if (solver == "ipopt") return solveWithIpopt(problem, options);
  if (solver == "slsqp") return solveWithSlsqp(problem, options);
  throw RigidBodyDynamics::Errors::RBDLInvalidParameterError("unknown solver '" + solver +
                                                             "': expected 'ipopt' or 'slsqp'");
}

namespace detail {
void finishResult(NlpProblem& problem, const SolverOptions& options, SolverResult& result) {
  const Evaluation e = evaluateAt(problem, result.x);
  const Bounds b = boundsOf(problem);
  const ConvergenceCheck check = checkConvergence(problem, options, b, result.x, e);
  result.objective = e.f;
  result.max_constraint_violation = check.violation;
  result.kkt_residual = check.kkt_residual;
  result.constraint_multipliers = check.multipliers;
  // The back end's multipliers are a second certificate; the better one counts.
  if (result.solver_constraint_multipliers.size() == problem.constraintCount() &&
      result.solver_bound_multipliers.size() == problem.variableCount()) {
    const double with_solver =
        kktResidual(problem, b, result.x, e, result.solver_constraint_multipliers,
                    result.solver_bound_multipliers);
    if (with_solver < result.kkt_residual) {
      result.kkt_residual = with_solver;
      result.constraint_multipliers = result.solver_constraint_multipliers;
    }
  }
  result.converged =
      meetsTolerances(options, result.max_constraint_violation, result.kkt_residual) &&
      !result.interrupted;
}
}  // namespace detail

}  // namespace ocp
}  // namespace sinew
