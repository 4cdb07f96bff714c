// The lift study's optimal-control problem (lift-model.md §7-§8): three
// phases (bend, load, lift) with their constraint sets, the path and boundary
// constraints of §7.3, the cost 1/4 integral of the squared activations
// (§7.4), bounds (§7.6) and the naive initial guess (§7.7), transcribed by
// direct multiple shooting (examples/ocp).
#ifndef SINEW_LIFT_LIFT_OCP_H
#define SINEW_LIFT_LIFT_OCP_H

#include "lift/lift_model.h"
#include "lift/muscles.h"
#include "lift/stoop2.h"

#include <ocp/multiple_shooting.h>

#include <memory>
#include <vector>

namespace sinew {
namespace lift {

/// Grid and tolerances of the study.
struct LiftOcpSettings {
  Case which = Case::HumanOnly;
  std::array<int, 3> intervals = {15, 12, 15};  ///< shooting intervals per phase (§7.2)
  double tolerance = 1e-8;                      ///< RKF45 absolute and relative tolerance (§7.5)
  int threads = 2;
};

/// Everything the OCP evaluates at one node: accelerations, multipliers and
/// the derived forces (§6.3), the joint torques of eq. 6 (and the motors).
struct LiftNodeState {
  VectorNd q, qdot, qddot, tau, lambda;
  PhaseForces forces;
};

/// The continuous problem for the multiple-shooting transcription.
class LiftShootingSystem : public ocp::ShootingSystem {
 public:
  LiftShootingSystem(Case which, const std::array<int, 3>& intervals);
  LiftShootingSystem(const LiftShootingSystem& other);
  std::unique_ptr<ocp::ShootingSystem> clone() const override;

  int stateSize() const override { return 2 * static_cast<int>(lift_.dofCount()); }
  int controlSize() const override;
  void dynamics(int phase, const VectorNd& x, const VectorNd& u, VectorNd& xdot) override;
  /// B exactly (qddot is linear in tau: the KKT inverse times the MTGs'
  /// d tau / d activation and the motors' peak torque); A by forward
  /// differences of the constrained dynamics (relative step 1e-7).
  void dynamicsJacobian(int phase, const VectorNd& x, const VectorNd& u, VectorNd& xdot,
                        MatrixNd& A, MatrixNd& B) override;
  double runningCost(int phase, const VectorNd& x, const VectorNd& u) override;
  void runningCostGradient(int phase, const VectorNd& x, const VectorNd& u, VectorNd& Lx,
                           VectorNd& Lu) override;
  int nodeConstraintCount(const ocp::NodeInfo& node) const override;
  void nodeConstraints(const ocp::NodeInfo& node, const VectorNd& x, const VectorNd& u,
                       VectorNd& c) override;
  void nodeConstraintBounds(const ocp::NodeInfo& node, VectorNd& lower,
                            VectorNd& upper) const override;
  VectorNd nodeConstraintScale(const ocp::NodeInfo& node) const override;
  void stateBounds(const ocp::NodeInfo& node, VectorNd& lower, VectorNd& upper) const override;
  void controlBounds(const ocp::NodeInfo& node, VectorNd& lower, VectorNd& upper) const override;
  VectorNd stateScale() const override;

  /// Constrained dynamics of a phase (0-based) at (x, u), with forces.
  LiftNodeState evaluateNode(int phase, const VectorNd& x, const VectorNd& u);
  const LiftModel& model() const { return lift_; }
  const LiftMuscles& muscles() const { return muscles_; }

 private:
  struct Row {
    double value, lower, upper, scale;
  };
  /// The rows of §7.3 at a node; values only when `state` is given.
  void collectRows(const ocp::NodeInfo& node, LiftNodeState* state, std::vector<Row>& rows) const;

  LiftModel lift_;
  LiftMuscles muscles_;
  std::array<int, 3> intervals_;
  std::vector<PhaseConstraints> phases_;  // bound to lift_'s model
  VectorNd start_pose_;
};

/// The §7.7 guess: poses interpolated linearly in time between the recorded
/// events (start 0 s, touch 1.50 s, off-ground 2.22 s, end 3.90 s) mapped onto
/// the nodes with the guessed durations (phase 3 compressed by 0.8), exo from
/// the pelvis, hip and lumbar angles, velocities 0, activations 0.1, motors 0.
ocp::ShootingTrajectory liftInitialGuess(const ocp::MultipleShootingProblem& problem,
                                         const LiftModel& lift);

/// The phases of §7.2 with the settings' interval counts.
std::vector<ocp::PhaseSpec> liftPhases(const LiftOcpSettings& settings);

}  // namespace lift
}  // namespace sinew

#endif
