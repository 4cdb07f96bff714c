// The Ipopt back end: a TNLP adapter around NlpProblem with one cached
// evaluation per point, a limited-memory Hessian and our progress line.
#include "solver_common.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>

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
  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override {
    update(n, x, new_x);
    obj_value = f_;
    return std::isfinite(f_);
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override {
    update(n, x, new_x);
    for (Index i = 0; i < n; ++i)
      grad_f[i] = gradient_[i];
    return true;
  }
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    update(n, x, new_x);
    for (Index i = 0; i < m; ++i)
      g[i] = g_[i];
    return g_.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index nele_jac, Index* iRow,
                  Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < nele_jac; ++k)
        iRow[k] = rows_[k], jCol[k] = cols_[k];
      return true;
    }
    update(n, x, new_x);
    for (Index k = 0; k < nele_jac; ++k)
      values[k] = jacobian_[k];
    return true;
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
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.x = Eigen::Map<const VectorNd>(x, n);
    static const char* names[] = {"success",
                                  "maximum iterations",
                                  "stopped at tiny step",
                                  "solved to acceptable level",
                                  "local infeasibility",
                                  "user requested stop",
                                  "feasible point found",
                                  "diverging iterates",
                                  "restoration failure",
                                  "error in step computation",
                                  "maximum CPU time exceeded"};
    const int code = static_cast<int>(status);
    if (result_.message.empty())
      result_.message = code >= 0 && code <= 10 ? names[code] : "internal error";
    if (status == Ipopt::MAXITER_EXCEEDED || status == Ipopt::CPUTIME_EXCEEDED)
      result_.interrupted = true;
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  void update(Index n, const Number* x, bool new_x) {
    if (!new_x && evaluated_) return;
    current_ = Eigen::Map<const VectorNd>(x, n);
    problem_.evaluate(current_, f_, gradient_, g_, jacobian_);
    ++result_.evaluations;
    evaluated_ = true;
  }

  NlpProblem& problem_;
  const SolverOptions& options_;
  SolverResult& result_;
  VectorNd x_lower_, x_upper_, g_lower_, g_upper_;
  std::vector<int> rows_, cols_;
  VectorNd current_, gradient_, g_, jacobian_;
  double f_ = 0.;
  bool evaluated_ = false;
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
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("max_cpu_time", options.max_seconds);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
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
