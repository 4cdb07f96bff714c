// The compact formulation of the lift OCP for dense solvers (NLopt SLSQP):
// the same problem as LiftShootingSystem in reduced coordinates (coordinate
// partitioning, Wehage & Haug 1982). The physics allows it because
//  - the feet never leave the ground: the pelvis pose follows from the joint
//    angles and the fixed foot pose (the foot is in effect the root);
//  - the box rests on the floor in phases 1-2 (its pose is the start pose) and
//    is welded to the hand in phase 3 (its pose follows from the hand's);
//  - the two lumbar joints move together: q_L2 = q_L1 + (their start offset);
//  - the exoskeleton's nine coordinates are held by its nine weld rows: they
//    follow from the human pose (a Newton solve of the welds from the §7.7
//    guess of that pose).
// The state is the eight independent joint angles (hip, knee, ankle, lumbar 1,
// neck, shoulder, elbow, wrist) and their rates: 16 instead of 30 (human-only)
// or 48 (with exo). Every evaluation reconstructs the full state of the phase
// and runs the full constrained model of the spec on it, so the dynamics and
// the constraint forces are the spec's by construction; the reduction only
// removes variables and the rows they made necessary (the start pose and the
// velocities of the dependent coordinates). Phase 2's hand-on-handle rows stay
// constraints of the reduced dynamics.
#ifndef SINEW_LIFT_COMPACT_OCP_H
#define SINEW_LIFT_COMPACT_OCP_H

#include "lift/lift_ocp.h"

#include <Eigen/LU>

#include <array>
#include <memory>
#include <vector>

namespace sinew {
namespace lift {

/// The lift OCP in reduced coordinates, both cases. It needs the lumbar
/// coupling in the dynamics (the default formulation); the coupling as node
/// rows throws RBDLMissingImplementationError when constructed.
class CompactLiftSystem : public ocp::ShootingSystem {
 public:
  CompactLiftSystem(Case which, const std::array<int, 3>& intervals,
                    LiftFormulation formulation = LiftFormulation());
  /// Member-wise: the full system's copy builds its own constraint sets.
  CompactLiftSystem(const CompactLiftSystem& other) = default;
  std::unique_ptr<ocp::ShootingSystem> clone() const override;

  int stateSize() const override { return 2 * static_cast<int>(independent_.size()); }
  /// x = [q; qdot]: the position rows of the dynamics are dq/dt = qdot.
  int secondOrderPositionCount() const override { return static_cast<int>(independent_.size()); }
  int controlSize() const override { return full_.controlSize(); }
  /// xdot_r = (qdot_i, qddot_i) of the full constrained dynamics at fullState().
  void dynamics(int phase, const VectorNd& x, const VectorNd& u, VectorNd& xdot) override;
  /// The full system's Jacobian chained with d x_full / d x_r: the position
  /// part N = [I; -G_d^-1 G_i] from the constraint Jacobian, the velocity part
  /// d(N qdot_i)/d q_i from d(G qdot)/dq (CalcConstraintsDerivatives): exact.
  void dynamicsJacobian(int phase, const VectorNd& x, const VectorNd& u, VectorNd& xdot,
                        MatrixNd& A, MatrixNd& B) override;
  double runningCost(int phase, const VectorNd& x, const VectorNd& u) override;
  void runningCostGradient(int phase, const VectorNd& x, const VectorNd& u, VectorNd& Lx,
                           VectorNd& Lu) override;
  int nodeConstraintCount(const ocp::NodeInfo& node) const override;
  void nodeConstraints(const ocp::NodeInfo& node, const VectorNd& x, const VectorNd& u,
                       VectorNd& c) override;
  /// The full system's exact node Jacobian chained with d x_full / d x_r.
  void nodeConstraintJacobian(const ocp::NodeInfo& node, const VectorNd& x, const VectorNd& u,
                              VectorNd& c, MatrixNd& dc_dx, MatrixNd& dc_du,
                              MatrixNd& dc_dtime) override;
  void nodeConstraintBounds(const ocp::NodeInfo& node, VectorNd& lower,
                            VectorNd& upper) const override;
  VectorNd nodeConstraintScale(const ocp::NodeInfo& node) const override;
  /// The independent coordinates' bounds of §7.6; lumbar 1 also within the
  /// lumbar-2 range shifted by the offset. The dependent coordinates' bounds
  /// (pelvis, box) are far from any pose the feet and the box allow.
  void stateBounds(const ocp::NodeInfo& node, VectorNd& lower, VectorNd& upper) const override;
  void controlBounds(const ocp::NodeInfo& node, VectorNd& lower, VectorNd& upper) const override;
  VectorNd stateScale() const override;

  /// The full state (q, qdot) of the spec model in phase `phase` (0-based)
  /// from a reduced state: positions by the closed-form maps above, dependent
  /// rates from the eliminated constraint rows, G_d qdot_d = -G_i qdot_i.
  VectorNd fullState(int phase, const VectorNd& x);
  /// The reduced state of a full state: the independent coordinates and rates.
  VectorNd reducedState(const VectorNd& full_x) const;
  /// Indices into the full q of the independent coordinates, in state order.
  const std::vector<int>& independentCoordinates() const { return independent_; }
  /// The full system (the spec model) this one reduces, with its formulation's
  /// reduced start and end rows.
  LiftShootingSystem& fullSystem() { return full_; }
  const LiftShootingSystem& fullSystem() const { return full_; }

 private:
  void checkState(const VectorNd& x, const char* what) const;
  /// q of the full model; UpdateKinematics has run on it (positions only).
  VectorNd fullPositions(int phase, const VectorNd& q_independent);
  /// Exo coordinates of q that close the phase's three welds (Newton); throws
  /// RBDLError naming the phase and the residual when they do not close.
  void closeExoWelds(int phase, VectorNd& q);
  /// d x_full / d x_r at x (exact), with full_x = fullState(phase, x).
  MatrixNd fullStateJacobian(int phase, const VectorNd& x, VectorNd& full_x);
  /// Full rates and the map N = d q / d q_i at q; Gd_lu, when given, receives the LU
  /// of the eliminated rows' Jacobian in the dependent coordinates.
  void fullRates(int phase, const VectorNd& q, const VectorNd& qdot_independent, VectorNd& qdot,
                 MatrixNd* N, Eigen::PartialPivLU<MatrixNd>* Gd_lu = nullptr);

  LiftShootingSystem full_;
  std::vector<int> independent_, dependent_;
  /// Per phase: the rows of its constraint set eliminated with the dependent
  /// coordinates (feet, box on floor or hand weld, lumbar coupling).
  std::array<std::vector<int>, 3> eliminated_rows_;
  VectorNd start_q_;
  double lumbar_offset_ = 0.;
  double foot_angle_ = 0.;                    ///< world pitch of the foot (rad)
  Vector3d heel_;                             ///< world heel position (m)
  std::vector<int> exo_;                      ///< exo coordinates (all dependent)
  std::array<std::vector<int>, 3> exo_rows_;  ///< per phase: the nine weld rows
  MatrixNd G_;                                // constraint Jacobian work array
};

/// Which transcription lift-study solves: the spec model (`full`, Ipopt) or
/// the reduced coordinates above (`compact`, for SLSQP).
enum class LiftTranscription { Full, Compact };

/// Grid of the compact formulation: 6/4/6 intervals, 580 variables human-only,
/// 614 with exo.
constexpr std::array<int, 3> kCompactIntervals = {6, 4, 6};

}  // namespace lift
}  // namespace sinew

#endif
