// The NLopt LD_SLSQP back end. SLSQP is dense (n x n quasi-Newton matrix,
// dense least-squares subproblems), so it suits compact formulations of a few
// hundred variables; NLopt may report success with constraints still
// violated, so the result is re-checked (detail::finishResult). NLopt knows
// only its own stopping tests: our convergence test (feasibility and the KKT
// residual, as finishResult) is run on the iterates as well, and a stop of
// NLopt's own before it passes restarts SLSQP from the last iterate.
#include "solver_common.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>

namespace sinew {
namespace ocp {

namespace {

constexpr double kInfinity = 1e19;

struct SlsqpContext {
  NlpProblem* problem;
  const SolverOptions* options;
  SolverResult* result;
  nlopt_opt opt;
  std::vector<int> rows, cols;
  detail::Bounds bounds;
  std::vector<int> equality_rows, upper_rows, lower_rows;  // g = gl; g <= gu; gl <= g
  VectorNd x;
  detail::Evaluation e;  // at x
  bool evaluated = false, have_derivatives = false;
  std::chrono::steady_clock::time_point start;
  int objective_calls = 0, iterates = 0;  // calls with and without derivatives; with them
  // Our convergence test on the iterates (objective calls with derivatives)
  // costs a dense QR of the active rows' Jacobian, so after one it waits
  // kCheckSpacing iterates for the next feasible one: counted, not timed, so
  // that a run takes the same path however fast the machine is.
  static constexpr int kCheckSpacing = 5;
  int next_check = 0;  // in iterates
  bool converged_iterate = false;
  VectorNd converged_x;

  /// Evaluates the problem at `point` unless it is the last point (with
  /// derivatives when asked: NLopt asks for none at line-search trial points).
  void update(unsigned n, const double* point, bool derivatives) {
    const Eigen::Map<const VectorNd> p(point, n);
    if (evaluated && p == x && (have_derivatives || !derivatives)) return;
    x = p;
    if (derivatives)
      problem->evaluate(x, e.f, e.gradient, e.g, e.jacobian);
    else
      problem->evaluateValues(x, e.f, e.g);
    ++result->evaluations;
    evaluated = true, have_derivatives = derivatives;
  }
  /// Writes the constraint rows `which` (sign +1: g - bound, -1: bound - g) and their gradients.
  void rowsOut(const std::vector<int>& which, const VectorNd& bound, double sign, unsigned n,
               double* out, double* grad) const {
    const size_t m = which.size();
    std::vector<int> position(static_cast<size_t>(e.g.size()), -1);
    for (size_t k = 0; k < m; ++k) {
      out[k] = sign * (e.g[which[k]] - bound[which[k]]);
      position[static_cast<size_t>(which[k])] = static_cast<int>(k);
    }
    if (!grad) return;
    std::fill(grad, grad + m * n, 0.);
    for (size_t k = 0; k < rows.size(); ++k) {
      const int p = position[static_cast<size_t>(rows[k])];
      if (p >= 0)
        grad[static_cast<size_t>(p) * n + static_cast<size_t>(cols[k])] +=
            sign * e.jacobian[static_cast<Eigen::Index>(k)];
    }
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  /// At an iterate (the last point, with derivatives) whose violation is
  /// `violation`: true when it passes our test, and then it is kept as converged_x.
  bool passesConvergenceTest(double violation) {
    if (violation > options->constraint_tolerance || iterates < next_check) return false;
    next_check = iterates + kCheckSpacing;
    if (!detail::checkConvergence(*problem, *options, bounds, x, e).passed) return false;
    converged_iterate = true, converged_x = x;
    return true;
  }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<SlsqpContext*>(data);
  c->update(n, x, grad != nullptr);
  if (grad)
    for (unsigned i = 0; i < n; ++i)
      grad[i] = c->e.gradient[i];
  ++c->objective_calls;
  if (grad) ++c->iterates;
  const double violation = detail::violation(c->bounds, c->x, c->e.g);
  if (c->options->progress)
    c->options->progress({c->objective_calls, c->e.f, violation, 0., c->elapsed()});
  c->result->iterations = c->objective_calls;
  if (grad && c->passesConvergenceTest(violation)) {
    c->result->message = "converged (our test at an iterate)";
    nlopt_force_stop(c->opt);
  } else if (interruptRequested()) {
    c->result->interrupted = true;
    c->result->message = "interrupted (Ctrl-C)";
    nlopt_force_stop(c->opt);
  }
  return c->e.f;
}

void equalities(unsigned m, double* out, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<SlsqpContext*>(data);
  c->update(n, x, grad != nullptr);
  (void)m;
  c->rowsOut(c->equality_rows, c->bounds.g_lower, 1., n, out, grad);
}

void inequalities(unsigned m, double* out, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<SlsqpContext*>(data);
  c->update(n, x, grad != nullptr);
  const size_t upper = c->upper_rows.size();
  c->rowsOut(c->upper_rows, c->bounds.g_upper, 1., n, out, grad);
  c->rowsOut(c->lower_rows, c->bounds.g_lower, -1., n, out + upper,
             grad ? grad + upper * n : nullptr);
  (void)m;
}

}  // namespace

SolverResult solveWithSlsqp(NlpProblem& problem, const SolverOptions& options) {
  SolverResult result;
  result.solver = "slsqp";
  detail::InterruptGuard guard;
  const unsigned n = static_cast<unsigned>(problem.variableCount());
  SlsqpContext c;
  c.problem = &problem, c.options = &options, c.result = &result;
  c.bounds = detail::boundsOf(problem);
  const detail::Bounds& b = c.bounds;
  problem.jacobianStructure(c.rows, c.cols);
  for (int r = 0; r < problem.constraintCount(); ++r) {
    if (b.g_lower[r] == b.g_upper[r]) {
      c.equality_rows.push_back(r);
      continue;
    }
    if (b.g_upper[r] < kInfinity) c.upper_rows.push_back(r);
    if (b.g_lower[r] > -kInfinity) c.lower_rows.push_back(r);
  }
  c.start = std::chrono::steady_clock::now();
  std::vector<double> lo(b.x_lower.data(), b.x_lower.data() + n),
      hi(b.x_upper.data(), b.x_upper.data() + n);
  const std::vector<double> eq_tol(c.equality_rows.size(), options.constraint_tolerance * 0.1);
  const std::vector<double> in_tol(c.upper_rows.size() + c.lower_rows.size(),
                                   options.constraint_tolerance * 0.1);
  // One SLSQP run from x within what is left of the limits.
  const auto run = [&](std::vector<double>& x) {
    c.opt = nlopt_create(NLOPT_LD_SLSQP, n);
    nlopt_set_lower_bounds(c.opt, lo.data());
    nlopt_set_upper_bounds(c.opt, hi.data());
    nlopt_set_min_objective(c.opt, objective, &c);
    if (!c.equality_rows.empty())
      nlopt_add_equality_mconstraint(c.opt, static_cast<unsigned>(eq_tol.size()), equalities, &c,
                                     eq_tol.data());
    if (!in_tol.empty())
      nlopt_add_inequality_mconstraint(c.opt, static_cast<unsigned>(in_tol.size()), inequalities,
                                       &c, in_tol.data());
    nlopt_set_ftol_rel(c.opt, 1e-14);
    nlopt_set_xtol_rel(c.opt, 1e-10);
    nlopt_set_maxeval(c.opt, std::max(1, options.max_iterations - c.objective_calls));
    nlopt_set_maxtime(c.opt, std::max(1e-3, options.max_seconds - c.elapsed()));
    double f = 0.;
    const nlopt_result status = nlopt_optimize(c.opt, x.data(), &f);
    nlopt_destroy(c.opt);
    return status;
  };
  const VectorNd x0 = problem.initialPoint();
  std::vector<double> x(x0.data(), x0.data() + n);
  for (unsigned i = 0; i < n; ++i)
    x[i] = std::min(std::max(x[i], lo[i]), hi[i]);
  // NLopt's own stops (ftol, xtol, roundoff) come before our test passes when
  // the quasi-Newton matrix has gone stale; SLSQP then restarts from its last
  // iterate with the identity, a few times while the limits allow.
  constexpr int kMaxRestarts = 5;
  int restarts = 0;
  nlopt_result status = NLOPT_SUCCESS;
  for (;;) {
    status = run(x);
    const bool own_stop = status == NLOPT_SUCCESS || status == NLOPT_FTOL_REACHED ||
                          status == NLOPT_XTOL_REACHED || status == NLOPT_ROUNDOFF_LIMITED;
    if (c.converged_iterate || !own_stop || restarts == kMaxRestarts ||
        c.elapsed() >= options.max_seconds || c.objective_calls >= options.max_iterations)
      break;
    // NLopt's final point is usually the last one evaluated with derivatives.
    const VectorNd point = Eigen::Map<const VectorNd>(x.data(), n);
    const bool evaluated = c.evaluated && c.have_derivatives && c.x == point;
    if (detail::checkConvergence(problem, options, b, point,
                                 evaluated ? c.e : detail::evaluateAt(problem, point))
            .passed)
      break;
    ++restarts;
  }
  result.x = c.converged_iterate ? c.converged_x : Eigen::Map<const VectorNd>(x.data(), n);
  result.seconds = c.elapsed();
  if (result.message.empty()) {
    switch (status) {
      case NLOPT_SUCCESS:
        result.message = "success";
        break;
      case NLOPT_FTOL_REACHED:
        result.message = "ftol reached";
        break;
      case NLOPT_XTOL_REACHED:
        result.message = "xtol reached";
        break;
      case NLOPT_MAXEVAL_REACHED:
        result.message = "maximum evaluations";
        result.interrupted = true;
        break;
      case NLOPT_MAXTIME_REACHED:
        result.message = "time limit";
        result.interrupted = true;
        break;
      case NLOPT_ROUNDOFF_LIMITED:
        result.message = "roundoff limited";
        break;
      default:
        result.message = "failure (NLopt code " + std::to_string(static_cast<int>(status)) + ")";
    }
  }
  if (restarts > 0)
    result.message += "; " + std::to_string(restarts) + (restarts == 1 ? " restart" : " restarts");
  detail::finishResult(problem, options, result);
  return result;
}

}  // namespace ocp
}  // namespace sinew
