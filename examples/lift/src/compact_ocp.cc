// The lift OCP in reduced coordinates (see compact_ocp.h).
#include "lift/compact_ocp.h"

#include <rbdl/Constraints.h>
#include <rbdl/rbdl_errors.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sinew {
namespace lift {

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

namespace {

/// World pitch (rad, about +y) of a body: E is RBDL's world-to-body rotation,
/// E = roty(theta) = [c 0 -s; 0 1 0; s 0 c] for a rotation theta about +y.
double worldPitch(Model& model, const VectorNd& q, unsigned int body) {
  const Matrix3d E = CalcBodyWorldOrientation(model, q, body, false);
  return std::atan2(E(2, 0), E(0, 0));
}

LiftFormulation compactFormulation(LiftFormulation f) {
  if (!f.lumbar_coupling_in_dynamics)
    throw Errors::RBDLMissingImplementationError(
        "compact lift formulation: the lumbar coupling is eliminated (q_L2 follows q_L1), so "
        "it cannot be a node row ('--lumbar-coupling nodes')");
  f.reduced_coordinates = true;
  return f;
}

}  // namespace

CompactLiftSystem::CompactLiftSystem(Case which, const std::array<int, 3>& intervals,
                                     LiftFormulation formulation)
    : full_(which, intervals, compactFormulation(formulation)) {
  const LiftModel& lift = full_.model();
  const Coordinates& c = lift.coordinates();
  independent_ = compactIndependentCoordinates(c);
  dependent_ = {c.pelvis_x, c.pelvis_z, c.pelvis_pitch, c.box_x, c.box_z, c.box_pitch, c.lumbar2};
  if (lift.hasExo())
    for (int i = c.exo_x; i <= c.exo_torso_module; ++i)
      exo_.push_back(i);
  dependent_.insert(dependent_.end(), exo_.begin(), exo_.end());
  for (int p = 0; p < 3; ++p) {
    const ConstraintRows& r = full_.phaseConstraints(p).rows;
    std::vector<int>& rows = eliminated_rows_[static_cast<size_t>(p)];
    rows = {r.heel_x, r.heel_z, r.toe_z};
    if (p < 2)
      rows.insert(rows.end(), {r.box_com_x, r.box_com_z, r.box_bottom_x});
    else
      rows.insert(rows.end(), {r.hand_weld, r.hand_weld + 1, r.hand_weld + 2});
    rows.push_back(r.lumbar_coupling);
    std::vector<int>& welds = exo_rows_[static_cast<size_t>(p)];
    if (lift.hasExo())
      for (int weld : r.exo_weld)
        welds.insert(welds.end(), {weld, weld + 1, weld + 2});
    rows.insert(rows.end(), welds.begin(), welds.end());
  }
  start_q_ = lift.startPose();
  lumbar_offset_ = start_q_[c.lumbar2] - start_q_[c.lumbar1];
  Model& model = full_.model().mutableModel();
  UpdateKinematicsCustom(model, &start_q_, nullptr, nullptr);
  foot_angle_ = worldPitch(model, start_q_, lift.foot);
  heel_ = CalcBodyToBaseCoordinates(model, start_q_, lift.foot, points::heel, false);
}

std::unique_ptr<ocp::ShootingSystem> CompactLiftSystem::clone() const {
  return std::make_unique<CompactLiftSystem>(*this);
}

void CompactLiftSystem::checkState(const VectorNd& x, const char* what) const {
  if (x.size() != stateSize()) {
    std::ostringstream msg;
    msg << "compact lift formulation, " << what << ": expected a reduced state of size "
        << stateSize() << ", got " << x.size();
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
}

VectorNd CompactLiftSystem::fullPositions(int phase, const VectorNd& q_independent) {
  const LiftModel& lift = full_.model();
  const Coordinates& c = lift.coordinates();
  Model& model = full_.model().mutableModel();
  VectorNd q = start_q_;
  for (size_t k = 0; k < independent_.size(); ++k)
    q[independent_[k]] = q_independent[static_cast<Eigen::Index>(k)];
  q[c.lumbar2] = q[c.lumbar1] + lumbar_offset_;
  // Pelvis: rotations about +y add up along the chain, and the planar root
  // translates along world x and z, so the foot's pitch fixes the pelvis pitch
  // and the heel's position then fixes the pelvis position.
  q[c.pelvis_x] = q[c.pelvis_z] = q[c.pelvis_pitch] = 0.;
  UpdateKinematicsCustom(model, &q, nullptr, nullptr);
  q[c.pelvis_pitch] = foot_angle_ - worldPitch(model, q, lift.foot);
  UpdateKinematicsCustom(model, &q, nullptr, nullptr);
  const Vector3d heel = CalcBodyToBaseCoordinates(model, q, lift.foot, points::heel, false);
  q[c.pelvis_x] = heel_.x() - heel.x();
  q[c.pelvis_z] = heel_.z() - heel.z();
  if (phase == 2) {
    // Welded: the box handle frame is the hand's grip frame (identity orientations).
    UpdateKinematicsCustom(model, &q, nullptr, nullptr);
    const Vector3d grip = CalcBodyToBaseCoordinates(model, q, lift.hand, points::grip, false);
    q[c.box_pitch] = worldPitch(model, q, lift.hand);
    q[c.box_x] = q[c.box_z] = 0.;
    UpdateKinematicsCustom(model, &q, nullptr, nullptr);
    const Vector3d handle =
        CalcBodyToBaseCoordinates(model, q, lift.box, points::box_handle, false);
    q[c.box_x] = grip.x() - handle.x();
    q[c.box_z] = grip.z() - handle.z();
  }
  if (!exo_.empty()) closeExoWelds(phase, q);
  UpdateKinematicsCustom(model, &q, nullptr, nullptr);
  return q;
}

void CompactLiftSystem::closeExoWelds(int phase, VectorNd& q) {
  // Newton on the nine weld rows in the nine exo coordinates from the §7.7
  // guess of the human pose: always the same start, so that the closed pose is
  // a function of the human pose (a start from the last closed pose would make
  // it depend on the order of evaluations, and could pick another branch).
  Model& model = full_.model().mutableModel();
  ConstraintSet& cs = const_cast<ConstraintSet&>(full_.phaseConstraints(phase).set);
  const std::vector<int>& rows = exo_rows_[static_cast<size_t>(phase)];
  const Eigen::Index ne = static_cast<Eigen::Index>(exo_.size());
  q = full_.model().exoGuess(q);
  VectorNd err = VectorNd::Zero(cs.size());
  MatrixNd Ge(ne, ne);
  double residual = 0.;
  constexpr int kMaxNewtonSteps = 30;
  for (int step = 0, converged_steps = 0; step < kMaxNewtonSteps; ++step) {
    UpdateKinematicsCustom(model, &q, nullptr, nullptr);
    CalcConstraintsPositionError(model, q, cs, err, false);
    residual = 0.;
    for (int r : rows)
      residual = std::max(residual, std::fabs(err[r]));
    if (!std::isfinite(residual)) break;
    // One more step after 1e-13 reaches the round-off floor (quadratic convergence).
    if (residual < 1e-13 && ++converged_steps > 1) return;
    CalcConstraintsJacobian(model, q, cs, G_, false);
    VectorNd e(ne);
    for (Eigen::Index r = 0; r < ne; ++r) {
      e[r] = err[rows[static_cast<size_t>(r)]];
      for (Eigen::Index k = 0; k < ne; ++k)
        Ge(r, k) = G_(rows[static_cast<size_t>(r)], exo_[static_cast<size_t>(k)]);
    }
    const VectorNd dq = Eigen::PartialPivLU<MatrixNd>(Ge).solve(e);
    for (Eigen::Index k = 0; k < ne; ++k)
      q[exo_[static_cast<size_t>(k)]] -= dq[k];
  }
  std::ostringstream msg;
  msg << "compact lift formulation, phase " << phase + 1
      << ": the exo welds do not close at this human pose (weld residual " << residual << " after "
      << kMaxNewtonSteps << " Newton steps)";
  throw Errors::RBDLError(msg.str());
}

void CompactLiftSystem::fullRates(int phase, const VectorNd& q, const VectorNd& qdot_independent,
                                  VectorNd& qdot, MatrixNd* N,
                                  Eigen::PartialPivLU<MatrixNd>* Gd_lu) {
  Model& model = full_.model().mutableModel();
  ConstraintSet& cs = const_cast<ConstraintSet&>(full_.phaseConstraints(phase).set);
  CalcConstraintsJacobian(model, q, cs, G_, false);
  const std::vector<int>& rows = eliminated_rows_[static_cast<size_t>(phase)];
  const Eigen::Index nd = static_cast<Eigen::Index>(dependent_.size());
  const Eigen::Index ni = static_cast<Eigen::Index>(independent_.size());
  MatrixNd Gd(nd, nd), Gi(nd, ni);
  for (Eigen::Index r = 0; r < nd; ++r) {
    for (Eigen::Index k = 0; k < nd; ++k)
      Gd(r, k) = G_(rows[static_cast<size_t>(r)], dependent_[static_cast<size_t>(k)]);
    for (Eigen::Index k = 0; k < ni; ++k)
      Gi(r, k) = G_(rows[static_cast<size_t>(r)], independent_[static_cast<size_t>(k)]);
  }
  const Eigen::PartialPivLU<MatrixNd> lu(Gd);
  const MatrixNd Nd = -lu.solve(Gi);
  if (Gd_lu) *Gd_lu = lu;
  qdot = VectorNd::Zero(q.size());
  const VectorNd qdot_dependent = Nd * qdot_independent;
  for (Eigen::Index k = 0; k < ni; ++k)
    qdot[independent_[static_cast<size_t>(k)]] = qdot_independent[k];
  for (Eigen::Index k = 0; k < nd; ++k)
    qdot[dependent_[static_cast<size_t>(k)]] = qdot_dependent[k];
  if (N) {
    *N = MatrixNd::Zero(q.size(), ni);
    for (Eigen::Index k = 0; k < ni; ++k)
      (*N)(independent_[static_cast<size_t>(k)], k) = 1.;
    for (Eigen::Index k = 0; k < nd; ++k)
      N->row(dependent_[static_cast<size_t>(k)]) = Nd.row(k);
  }
}

VectorNd CompactLiftSystem::fullState(int phase, const VectorNd& x) {
  checkState(x, "fullState");
  if (phase < 0 || phase > 2) {
    std::ostringstream msg;
    msg << "compact lift formulation: phase " << phase << " does not exist (expected 0, 1 or 2)";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  const Eigen::Index ni = static_cast<Eigen::Index>(independent_.size());
  const VectorNd q = fullPositions(phase, x.head(ni));
  VectorNd qdot;
  fullRates(phase, q, x.tail(ni), qdot, nullptr);
  VectorNd full(2 * q.size());
  full << q, qdot;
  return full;
}

VectorNd CompactLiftSystem::reducedState(const VectorNd& full_x) const {
  const Eigen::Index n = static_cast<Eigen::Index>(full_.model().dofCount());
  if (full_x.size() != 2 * n) {
    std::ostringstream msg;
    msg << "compact lift formulation, reducedState: expected a full state of size " << 2 * n
        << ", got " << full_x.size();
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  const Eigen::Index ni = static_cast<Eigen::Index>(independent_.size());
  VectorNd x(2 * ni);
  for (Eigen::Index k = 0; k < ni; ++k) {
    x[k] = full_x[independent_[static_cast<size_t>(k)]];
    x[ni + k] = full_x[n + independent_[static_cast<size_t>(k)]];
  }
  return x;
}

void CompactLiftSystem::dynamics(int phase, const VectorNd& x, const VectorNd& u, VectorNd& xdot) {
  const VectorNd full_x = fullState(phase, x);
  VectorNd full_xdot;
  full_.dynamics(phase, full_x, u, full_xdot);
  xdot = reducedState(full_xdot);
}

MatrixNd CompactLiftSystem::fullStateJacobian(int phase, const VectorNd& x, VectorNd& full_x) {
  checkState(x, "fullStateJacobian");
  const Eigen::Index ni = static_cast<Eigen::Index>(independent_.size());
  const Eigen::Index n = static_cast<Eigen::Index>(full_.model().dofCount());
  const VectorNd q = fullPositions(phase, x.head(ni));
  VectorNd qdot;
  MatrixNd N;
  Eigen::PartialPivLU<MatrixNd> Gd_lu;
  fullRates(phase, q, x.tail(ni), qdot, &N, &Gd_lu);
  full_x.resize(2 * n);
  full_x << q, qdot;
  // d x_full / d x_r = [N 0; d(N qdot_i)/d q_i N]. Along q(q_i) with qdot_i fixed the
  // eliminated rows keep G_E(q) qdot = 0, so d(G_E qdot)/dq N + G_E d qdot/d q_i = 0, and
  // d qdot/d q_i has no independent rows: G_d (d qdot_d/d q_i) = -d(G_E qdot)/dq N.
  MatrixNd T = MatrixNd::Zero(2 * n, 2 * ni);
  T.topLeftCorner(n, ni) = N;
  T.bottomRightCorner(n, ni) = N;
  Model& model = full_.model().mutableModel();
  ConstraintSet& cs = const_cast<ConstraintSet&>(full_.phaseConstraints(phase).set);
  ConstraintDerivatives d;
  CalcConstraintsDerivatives(model, model.internalData(), q, qdot, VectorNd::Zero(n),
                             VectorNd::Zero(static_cast<Eigen::Index>(cs.size())), cs, d);
  const std::vector<int>& rows = eliminated_rows_[static_cast<size_t>(phase)];
  MatrixNd dvel_dqi(static_cast<Eigen::Index>(rows.size()), ni);
  for (size_t r = 0; r < rows.size(); ++r)
    dvel_dqi.row(static_cast<Eigen::Index>(r)) = d.dvel_dq.row(rows[r]) * N;
  const MatrixNd dqdot_dependent = -Gd_lu.solve(dvel_dqi);
  for (size_t k = 0; k < dependent_.size(); ++k)
    T.block(n + dependent_[k], 0, 1, ni) = dqdot_dependent.row(static_cast<Eigen::Index>(k));
  return T;
}

void CompactLiftSystem::dynamicsJacobian(int phase, const VectorNd& x, const VectorNd& u,
                                         VectorNd& xdot, MatrixNd& A, MatrixNd& B) {
  const Eigen::Index ni = static_cast<Eigen::Index>(independent_.size());
  const Eigen::Index n = static_cast<Eigen::Index>(full_.model().dofCount());
  VectorNd full_x, full_xdot;
  const MatrixNd T = fullStateJacobian(phase, x, full_x);
  MatrixNd full_A, full_B;
  full_.dynamicsJacobian(phase, full_x, u, full_xdot, full_A, full_B);
  xdot = reducedState(full_xdot);
  A = MatrixNd::Zero(2 * ni, 2 * ni);
  A.topRightCorner(ni, ni).setIdentity();
  B = MatrixNd::Zero(2 * ni, full_B.cols());
  for (Eigen::Index k = 0; k < ni; ++k) {
    const Eigen::Index row = n + independent_[static_cast<size_t>(k)];
    A.row(ni + k) = full_A.row(row) * T;
    B.row(ni + k) = full_B.row(row);
  }
}

double CompactLiftSystem::runningCost(int phase, const VectorNd&, const VectorNd& u) {
  return full_.runningCost(phase, VectorNd(), u);  // activations only (§7.4)
}

void CompactLiftSystem::runningCostGradient(int phase, const VectorNd& x, const VectorNd& u,
                                            VectorNd& Lx, VectorNd& Lu) {
  full_.runningCostGradient(phase, x, u, Lx, Lu);  // no state dependence: Lx = 0 of x's size
}

int CompactLiftSystem::nodeConstraintCount(const ocp::NodeInfo& node) const {
  return full_.nodeConstraintCount(node);
}

void CompactLiftSystem::nodeConstraints(const ocp::NodeInfo& node, const VectorNd& x,
                                        const VectorNd& u, VectorNd& c) {
  full_.nodeConstraints(node, fullState(node.phase, x), u, c);
}

void CompactLiftSystem::nodeConstraintJacobian(const ocp::NodeInfo& node, const VectorNd& x,
                                               const VectorNd& u, VectorNd& c, MatrixNd& dc_dx,
                                               MatrixNd& dc_du, MatrixNd& dc_dtime) {
  VectorNd full_x;
  const MatrixNd T = fullStateJacobian(node.phase, x, full_x);
  MatrixNd dc_dfull_x;
  full_.nodeConstraintJacobian(node, full_x, u, c, dc_dfull_x, dc_du, dc_dtime);
  dc_dx = dc_dfull_x * T;
}

void CompactLiftSystem::nodeConstraintBounds(const ocp::NodeInfo& node, VectorNd& lower,
                                             VectorNd& upper) const {
  full_.nodeConstraintBounds(node, lower, upper);
}

VectorNd CompactLiftSystem::nodeConstraintScale(const ocp::NodeInfo& node) const {
  return full_.nodeConstraintScale(node);
}

void CompactLiftSystem::stateBounds(const ocp::NodeInfo& node, VectorNd& lower,
                                    VectorNd& upper) const {
  VectorNd full_lower, full_upper;
  full_.stateBounds(node, full_lower, full_upper);
  lower = reducedState(full_lower), upper = reducedState(full_upper);
  const Coordinates& c = full_.model().coordinates();
  const Eigen::Index lumbar =
      std::find(independent_.begin(), independent_.end(), c.lumbar1) - independent_.begin();
  lower[lumbar] = std::max(lower[lumbar], full_lower[c.lumbar2] - lumbar_offset_);
  upper[lumbar] = std::min(upper[lumbar], full_upper[c.lumbar2] - lumbar_offset_);
}

void CompactLiftSystem::controlBounds(const ocp::NodeInfo& node, VectorNd& lower,
                                      VectorNd& upper) const {
  full_.controlBounds(node, lower, upper);
}

VectorNd CompactLiftSystem::stateScale() const {
  return reducedState(full_.stateScale());
}

}  // namespace lift
}  // namespace sinew
