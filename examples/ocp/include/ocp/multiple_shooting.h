// Direct multiple shooting (Bock & Plitt 1984) of a multi-phase optimal
// control problem: node states and controls are variables, controls are
// piecewise linear and continuous across phases, each interval is integrated
// with adaptive RKF45 together with a Lagrange-cost quadrature state, and the
// interval sensitivities are the exact derivatives of the integration scheme
// on the frozen step sequence (internal numerical differentiation with
// forward sensitivities through the Runge-Kutta stages).
#ifndef SINEW_OCP_MULTIPLE_SHOOTING_H
#define SINEW_OCP_MULTIPLE_SHOOTING_H

#include "ocp/nlp.h"
#include "ocp/rkf45.h"

#include <memory>
#include <string>
#include <vector>

namespace sinew {
namespace ocp {

/// One phase: number of shooting intervals and its duration (s); fixed when
/// min_duration == max_duration.
struct PhaseSpec {
  std::string name;
  int intervals;
  double duration_guess, min_duration, max_duration;
  bool freeDuration() const { return max_duration > min_duration; }
};

/// Where a node lies: global node index, phase, index within the phase, time
/// (s) and the phase's start time and duration.
struct NodeInfo {
  int node, phase, index_in_phase;
  double time, phase_start, phase_duration;
  bool last;  ///< the final node of the problem
};

/// The continuous problem: time-invariant dynamics and cost per phase, node
/// constraints and bounds. One instance per thread (clone()).
class ShootingSystem {
 public:
  virtual ~ShootingSystem() = default;
  virtual std::unique_ptr<ShootingSystem> clone() const = 0;
  virtual int stateSize() const = 0;
  virtual int controlSize() const = 0;
  /// xdot = f_phase(x, u).
  virtual void dynamics(int phase, const VectorNd& x, const VectorNd& u, VectorNd& xdot) = 0;
  /// A = df/dx and B = df/du at (x, u), with xdot = f. The default uses
  /// central differences of dynamics(); override with exact derivatives.
  virtual void dynamicsJacobian(int phase, const VectorNd& x, const VectorNd& u, VectorNd& xdot,
                                MatrixNd& A, MatrixNd& B);
  /// p > 0 declares a second-order system: x = [q; qdot; rest] with q and
  /// qdot of size p and dq/dt = qdot exactly, so that the top p rows of A are
  /// [0 I 0] and those of B are zero. The sensitivities then skip the
  /// products of those rows (about half the work of a mechanical system);
  /// integration throws IntegrationError naming the row if A or B disagree.
  virtual int secondOrderPositionCount() const { return 0; }
  /// Lagrange cost integrand L_phase(x, u) and its gradient.
  virtual double runningCost(int phase, const VectorNd& x, const VectorNd& u) = 0;
  virtual void runningCostGradient(int phase, const VectorNd& x, const VectorNd& u, VectorNd& Lx,
                                   VectorNd& Lu);
  /// Constraints lower <= c(x, u) <= upper at a node (their number may depend on the node).
  virtual int nodeConstraintCount(const NodeInfo&) const { return 0; }
  virtual void nodeConstraints(const NodeInfo&, const VectorNd& x, const VectorNd& u, VectorNd& c) {
    (void)x, (void)u, c.resize(0);
  }
  /// c = nodeConstraints(node, x, u) and its derivatives: dc_dx (rows x stateSize()), dc_du
  /// (rows x controlSize()) and dc_dtime (rows x 3: with respect to node.time,
  /// node.phase_start and node.phase_duration, in s, each with the other two fixed; the
  /// problem chains them to the phase durations). The default takes central differences
  /// of nodeConstraints(); override with exact derivatives.
  virtual void nodeConstraintJacobian(const NodeInfo& node, const VectorNd& x, const VectorNd& u,
                                      VectorNd& c, MatrixNd& dc_dx, MatrixNd& dc_du,
                                      MatrixNd& dc_dtime);
  virtual void nodeConstraintBounds(const NodeInfo&, VectorNd& lower, VectorNd& upper) const {
    lower.resize(0), upper.resize(0);
  }
  /// Row scale of the node constraints (the NLP sees c / scale); default 1.
  virtual VectorNd nodeConstraintScale(const NodeInfo& node) const {
    return VectorNd::Ones(nodeConstraintCount(node));
  }
  /// Bounds of node states and controls; default unbounded.
  virtual void stateBounds(const NodeInfo&, VectorNd& lower, VectorNd& upper) const;
  virtual void controlBounds(const NodeInfo&, VectorNd& lower, VectorNd& upper) const;
  /// Variable scales (the NLP sees x / scale); default 1.
  virtual VectorNd stateScale() const { return VectorNd::Ones(stateSize()); }
  virtual VectorNd controlScale() const { return VectorNd::Ones(controlSize()); }
};

/// A solution or guess in physical units.
struct ShootingTrajectory {
  std::vector<VectorNd> states, controls;  ///< one per node
  std::vector<double> durations;           ///< one per phase (s)
};

struct ShootingOptions {
  Rkf45Options integrator;  ///< default tolerances 1e-8
  int threads = 2;          ///< intervals are integrated in parallel
  double cost_scale = 1.;   ///< the NLP minimises cost / cost_scale
};

/// The multiple-shooting NLP. Variables (scaled): node states s_0 ... s_N,
/// node controls u_0 ... u_N, then the free phase durations.
class MultipleShootingProblem : public NlpProblem {
 public:
  MultipleShootingProblem(const ShootingSystem& system, std::vector<PhaseSpec> phases,
                          ShootingOptions options = ShootingOptions());

  int nodeCount() const { return node_count_; }
  int intervalCount() const { return node_count_ - 1; }
  const std::vector<PhaseSpec>& phases() const { return phases_; }
  NodeInfo nodeInfo(int node, const std::vector<double>& durations) const;

  void setInitialGuess(const ShootingTrajectory& guess);
  VectorNd encode(const ShootingTrajectory& trajectory) const;
  ShootingTrajectory decode(const VectorNd& z) const;

  /// The integrated state at the end of interval k from the trajectory's
  /// node state and controls, with samples every `samples` sub-steps (for output).
  std::vector<std::pair<double, VectorNd>> integrateInterval(const ShootingTrajectory& trajectory,
                                                             int interval, int samples) const;

  /// One sample of a trajectory between its nodes.
  struct Sample {
    double time;  ///< s
    int phase;    ///< 0-based
    VectorNd x;   ///< the integrated state
    VectorNd u;   ///< the piecewise-linear control there
  };
  /// The whole trajectory sampled `per_interval` times per interval (the
  /// node itself first, then evenly in time), and the last node: the
  /// integrated states of integrateInterval with their controls.
  std::vector<Sample> denseSamples(const ShootingTrajectory& trajectory, int per_interval) const;

  // NlpProblem
  int variableCount() const override { return variable_count_; }
  int constraintCount() const override { return constraint_count_; }
  void bounds(VectorNd& x_lower, VectorNd& x_upper, VectorNd& g_lower,
              VectorNd& g_upper) const override;
  VectorNd initialPoint() const override { return initial_point_; }
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override;
  void evaluate(const VectorNd& z, double& f, VectorNd& gradient, VectorNd& g,
                VectorNd& jacobian) override;
  /// The integrations without sensitivities; their step sequences are kept,
  /// so that a following evaluate() at the same point reuses them.
  void evaluateValues(const VectorNd& z, double& f, VectorNd& g) override;

  /// Integrator statistics of the last evaluation, summed over intervals.
  const Rkf45Statistics& lastIntegration() const { return last_stats_; }

 private:
  struct IntervalResult {
    VectorNd end_state;  ///< x at the interval's end
    double cost;
    MatrixNd sensitivity;  ///< (nx + 1) x (nx + 2 nu + 1): d(x_end, cost)/d(s_k, u_k, u_k+1, delta)
    Rkf45Statistics stats;
    std::vector<double> grid;  ///< accepted step points in normalised time [0, 1]
  };
  /// Integrates interval k (adaptive pass, unless out.grid is already set)
  /// and, with `sensitivities`, differentiates the frozen step sequence.
  void integrate(ShootingSystem& system, int phase, const VectorNd& s, const VectorNd& u0,
                 const VectorNd& u1, double delta, bool sensitivities, IntervalResult& out) const;
  /// All intervals on the threads; reuses the step sequences of the last
  /// evaluateValues() when z is the same point.
  void integrateAll(const VectorNd& z, const ShootingTrajectory& t, bool sensitivities,
                    std::vector<IntervalResult>& results);
  /// Node constraint values (scaled), rows node_rows_[0] onwards of g.
  void nodeConstraintValues(const ShootingTrajectory& t, VectorNd& g);
  int phaseOfInterval(int k) const { return interval_phase_[static_cast<size_t>(k)]; }
  int stateIndex(int node) const { return node * nx_; }
  int controlIndex(int node) const { return node_count_ * nx_ + node * nu_; }

  std::vector<std::unique_ptr<ShootingSystem>> systems_;  // one per thread
  std::vector<PhaseSpec> phases_;
  ShootingOptions options_;
  int nx_, nu_, node_count_, variable_count_, constraint_count_;
  std::vector<int> interval_phase_, duration_index_;  // per phase: variable index or -1
  std::vector<int> node_rows_;                        // first row of each node's constraints
  VectorNd state_scale_, control_scale_;
  VectorNd initial_point_;
  std::vector<int> jac_rows_, jac_cols_;
  Rkf45Statistics last_stats_;
  VectorNd grid_point_;                     // z of the kept step sequences
  std::vector<std::vector<double>> grids_;  // per interval
};

}  // namespace ocp
}  // namespace sinew

#endif
