// Sinew::ocp from a user's project: move a unit mass by 1 m in 1 s, from rest
// to rest, with minimum integral of the squared force (cost 12, u = 6 - 12 t).
#include <ocp/multiple_shooting.h>
#include <ocp/nlp.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace {

using sinew::ocp::MatrixNd;
using sinew::ocp::NodeInfo;
using sinew::ocp::VectorNd;

class PointMass : public sinew::ocp::ShootingSystem {
 public:
  std::unique_ptr<ShootingSystem> clone() const override {
    return std::make_unique<PointMass>(*this);
  }
  int stateSize() const override { return 2; }    // position (m), velocity (m/s)
  int controlSize() const override { return 1; }  // force (N) on 1 kg
  void dynamics(int, const VectorNd& x, const VectorNd& u, VectorNd& xdot) override {
    xdot = VectorNd(2);
    xdot << x[1], u[0];
  }
  double runningCost(int, const VectorNd&, const VectorNd& u) override { return u[0] * u[0]; }
  int nodeConstraintCount(const NodeInfo& node) const override {
    return node.node == 0 || node.last ? 2 : 0;
  }
  void nodeConstraints(const NodeInfo& node, const VectorNd& x, const VectorNd&,
                       VectorNd& c) override {
    c = nodeConstraintCount(node) == 2 ? x : VectorNd(0);
  }
  void nodeConstraintBounds(const NodeInfo& node, VectorNd& lower, VectorNd& upper) const override {
    lower = upper = VectorNd::Zero(nodeConstraintCount(node));
    if (node.last) lower[0] = upper[0] = 1.;
  }
};

}  // namespace

int main() {
  bool ok = true;
  for (const std::string solver : {"ipopt", "slsqp"}) {
    sinew::ocp::MultipleShootingProblem problem(PointMass(), {{"move", 6, 1., 1., 1.}});
    const sinew::ocp::SolverResult r = sinew::ocp::solve(solver, problem, {});
    std::printf("ocp consumer: %s cost %.6f, %s\n", solver.c_str(), r.objective,
                r.converged ? "converged" : "not converged");
    ok = ok && r.converged && std::fabs(r.objective - 12.) < 1e-5;
  }
  std::printf("%s\n", ok ? "ocp consumer: ok" : "ocp consumer: FAILED");
  return ok ? 0 : 1;
}
