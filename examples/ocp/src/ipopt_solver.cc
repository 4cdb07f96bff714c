// The Ipopt back end: a TNLP adapter around NlpProblem with one cached
// evaluation per point, a limited-memory Hessian and our progress line.
#include "solver_common.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace sinew {
namespace ocp {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class IpoptAdapter : public Ipopt::TNLP {
 public:
  IpoptAdapter(NlpProblem& problem, const SolverOptions& options, SolverResult& result)
      : problem_(problem), options_(options), result_(result) {
    problem_.bounds(x_lower_, x_upper_, g_lower_, g_upper_);
    problem_.jacobianStructure(rows_, cols_);
    start_ = std::chrono::steady_clock::now();
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.variableCount();
    m = problem_.constraintCount();
    nnz_jac_g = static_cast<Index>(rows_.size());
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i)
      x_l[i] = x_lower_[i], x_u[i] = x_upper_[i];
    for (Index i = 0; i < m; ++i)
      g_l[i] = g_lower_[i], g_u[i] = g_upper_[i];
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x) {
      const VectorNd x0 = problem_.initialPoint();
      for (Index i = 0; i < n; ++i)
        x[i] = x0[i];
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    const Values* v = values(n, x);
    if (v == nullptr) return false;
    obj_value = v->f;
    return std::isfinite(v->f);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    if (!derivatives(n, x)) return false;
    for (Index i = 0; i < n; ++i)
      grad_f[i] = gradient_[i];
    return gradient_.allFinite();
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Values* v = values(n, x);
    if (v == nullptr) return false;
    for (Index i = 0; i < m; ++i)
      g[i] = v->g[i];
    return v->g.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < nele_jac; ++k)
        iRow[k] = rows_[k], jCol[k] = cols_[k];
      return true;
    }
    if (!derivatives(n, x)) return false;
    for (Index k = 0; k < nele_jac; ++k)
      values[k] = jacobian_[k];
    return jacobian_.allFinite();
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr,
                             Number, Number, Number d_norm, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.iterations = iter;
    if (options_.progress) options_.progress({iter, obj_value, inf_pr, d_norm, elapsed()});
    if (interruptRequested()) {
      result_.interrupted = true;
      result_.message = "interrupted (Ctrl-C)";
      return false;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.x = Eigen::Map<const VectorNd>(x, n);
    if (z_L != nullptr && z_U != nullptr && lambda != nullptr) {
      result_.solver_bound_multipliers =
          Eigen::Map<const VectorNd>(z_U, n) - Eigen::Map<const VectorNd>(z_L, n);
      result_.solver_constraint_multipliers = Eigen::Map<const VectorNd>(lambda, m);
    }
    if (result_.message.empty()) result_.message = statusName(status);
    if (!last_error_.empty() && status != Ipopt::SUCCESS)
      result_.message += "; last failed evaluation: " + last_error_;
    if (status == Ipopt::MAXITER_EXCEEDED || status == Ipopt::CPUTIME_EXCEEDED)
      result_.interrupted = true;
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  static const char* statusName(Ipopt::SolverReturn status) {
    switch (status) {
      case Ipopt::SUCCESS:
        return "success";
      case Ipopt::MAXITER_EXCEEDED:
        return "maximum iterations";
      case Ipopt::CPUTIME_EXCEEDED:
        return "time limit";
      case Ipopt::STOP_AT_TINY_STEP:
        return "stopped at a tiny step";
      case Ipopt::STOP_AT_ACCEPTABLE_POINT:
        return "solved to an acceptable level";
      case Ipopt::LOCAL_INFEASIBILITY:
        return "converged to a locally infeasible point";
      case Ipopt::USER_REQUESTED_STOP:
        return "stopped by the user";
      case Ipopt::DIVERGING_ITERATES:
        return "diverging iterates";
      case Ipopt::RESTORATION_FAILURE:
        return "restoration phase failed";
      case Ipopt::ERROR_IN_STEP_COMPUTATION:
        return "error in the step computation";
      case Ipopt::INVALID_NUMBER_DETECTED:
        return "non-finite value in the problem functions";
      case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM:
        return "too few degrees of freedom";
      default:
        return "Ipopt internal error";
    }
  }
  static bool same(const VectorNd& cached, Index n, const Number* x) {
    return cached.size() == n && std::equal(x, x + n, cached.data());
  }
  // One evaluation per point: values for trial points, values with
  // derivatives where Ipopt asks for them. A failed evaluation (an integrator
  // error at a wild trial point) returns false, so Ipopt shortens the step.
  struct Values {
    VectorNd x;
    double f = 0.;
    VectorNd g;
    bool ok = false;
  };
  const Values* values(Index n, const Number* x) {
    for (const Values* v : {&full_, &trial_})
      if (same(v->x, n, x)) return v->ok ? v : nullptr;
    trial_.x = Eigen::Map<const VectorNd>(x, n);
    trial_.ok = guarded([&] { problem_.evaluateValues(trial_.x, trial_.f, trial_.g); });
    return trial_.ok ? &trial_ : nullptr;
  }
  bool derivatives(Index n, const Number* x) {
    if (same(full_.x, n, x)) return full_.ok;
    full_.x = Eigen::Map<const VectorNd>(x, n);
    full_.ok = guarded([&] { problem_.evaluate(full_.x, full_.f, gradient_, full_.g, jacobian_); });
    return full_.ok;
  }
  template <typename Work>
  bool guarded(Work&& work) {
    ++result_.evaluations;
    try {
      work();
      return true;
    } catch (const std::exception& e) {
      last_error_ = e.what();
      if (options_.ipopt_print_level > 0) std::fprintf(stderr, "evaluation failed: %s\n", e.what());
      return false;
    }
  }

  NlpProblem& problem_;
  const SolverOptions& options_;
  SolverResult& result_;
  VectorNd x_lower_, x_upper_, g_lower_, g_upper_;
  std::vector<int> rows_, cols_;
  Values full_, trial_;  // the last point with derivatives, the last trial point
  VectorNd gradient_, jacobian_;
  std::string last_error_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

SolverResult solveWithIpopt(NlpProblem& problem, const SolverOptions& options) {
  SolverResult result;
  result.solver = "ipopt";
  detail::InterruptGuard guard;
  Ipopt::SmartPtr<IpoptAdapter> adapter = new IpoptAdapter(problem, options, result);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", options.ipopt_print_level);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  // Ipopt's own test is on the scaled problem and accepts an unscaled dual
  // infeasibility up to 1 by default; ask for the tolerance our re-check applies.
  app->Options()->SetNumericValue("dual_inf_tol", options.tolerance);
  app->Options()->SetNumericValue("compl_inf_tol", options.tolerance);
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("max_cpu_time", options.max_seconds);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (options.warm_start) {
    app->Options()->SetNumericValue("bound_push", 1e-9);
    app->Options()->SetNumericValue("bound_frac", 1e-9);
    app->Options()->SetNumericValue("mu_init", 1e-6);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.message = "Ipopt failed to initialise";
    result.x = problem.initialPoint();
  } else {
    app->OptimizeTNLP(adapter);
  }
  result.seconds = adapter->elapsed();
  if (result.x.size() == 0) result.x = problem.initialPoint();
  detail::finishResult(problem, options, result);
  return result;
}

}  // namespace ocp
}  // namespace sinew
