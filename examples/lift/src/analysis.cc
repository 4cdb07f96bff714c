// Static and recorded-motion inverse dynamics of the lift model (see analysis.h).
#include "lift/analysis.h"

#include <rbdl/rbdl_errors.h>

#include <cmath>
#include <sstream>

namespace sinew {
namespace lift {

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

StaticEquilibrium staticEquilibrium(const LiftModel& model, const LiftMuscles& muscles, Phase phase,
                                    const VectorNd& q) {
  const Model& m = model.model();
  if (q.size() != static_cast<Eigen::Index>(m.q_size)) {
    std::ostringstream msg;
    msg << "staticEquilibrium: expected q of size " << m.q_size << ", got " << q.size();
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  PhaseConstraints pc = model.constraints(phase);
  Data data = m.internalData();
  const unsigned int n = m.dof_count;
  const VectorNd zero = VectorNd::Zero(n);
  // At rest, H qdd + C = tau + G^T lambda reduces to S^T tau_a + G^T lambda = g(q).
  VectorNd gravity(n);
  NonlinearEffects(m, data, q, zero, gravity);
  MatrixNd G(pc.set.size(), n);
  CalcConstraintsJacobian(m, data, q, pc.set, G, true);
  const auto joints = model.coordinates().actuatedHumanJoints();
  const Eigen::Index na = static_cast<Eigen::Index>(joints.size()), nc = G.rows();
  MatrixNd A = MatrixNd::Zero(n, na + nc);
  for (Eigen::Index k = 0; k < na; ++k)
    A(joints[k], k) = 1.;
  A.rightCols(nc) = G.transpose();
  const Eigen::CompleteOrthogonalDecomposition<MatrixNd> solver(A);
  const VectorNd x = solver.solve(gravity);
  const double residual = (A * x - gravity).norm();
  if (!(residual <= 1e-8 * std::max(1., gravity.norm()))) {
    std::ostringstream msg;
    msg << "staticEquilibrium: phase '" << phaseName(phase)
        << "': no joint torques and constraint forces hold this pose at rest (residual " << residual
        << " N)";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  StaticEquilibrium result;
  result.q = q;
  result.tau = VectorNd::Zero(n);
  for (Eigen::Index k = 0; k < na; ++k)
    result.tau[joints[k]] = x[k];
  result.lambda = x.tail(nc);
  result.forces = model.forces(pc, q, result.lambda);
  result.activations = muscles.activationsFor(q, zero, result.tau);
  return result;
}

AbsoluteStatistics absoluteStatistics(const std::vector<double>& x, const std::vector<double>& t) {
  AbsoluteStatistics s;
  if (x.empty()) return s;
  for (size_t i = 0; i < x.size(); ++i) {
    s.mean += std::fabs(x[i]);
    if (std::fabs(x[i]) > s.peak) s.peak = std::fabs(x[i]), s.peak_time = t[i];
  }
  s.mean /= static_cast<double>(x.size());
  for (double v : x)
    s.sd += (std::fabs(v) - s.mean) * (std::fabs(v) - s.mean);
  s.sd = x.size() > 1 ? std::sqrt(s.sd / static_cast<double>(x.size() - 1)) : 0.;
  return s;
}

namespace {

/// Spatial force (base coordinates, about the base origin) of a planar force
/// (fx, fz) applied at world point p plus a moment my about +y.
SpatialVector planarForceAt(const Vector3d& p, double fx, double fz, double my) {
  return SpatialVector(0., p.z() * fx - p.x() * fz + my, 0., fx, 0., fz);
}

}  // namespace

RecordedLiftAnalysis analyseRecordedLift(const LiftModel& human_only, const LiftMuscles& muscles,
                                         const Stoop2Trial& trial) {
  if (human_only.hasExo())
    throw Errors::RBDLInvalidParameterError(
        "analyseRecordedLift: the recorded subject wore no exoskeleton; use the human-only model");
  const Model& m = human_only.model();
  const Coordinates& c = human_only.coordinates();
  Data data = m.internalData();
  RecordedLiftAnalysis r;
  const int rows = trial.rows();
  const int last_loaded = trial.lastLoadedRow();
  std::vector<SpatialVector> f_ext(m.mBodies.size(), SpatialVector::Zero());
  VectorNd tau(m.dof_count);
  for (int i = 0; i < rows; ++i) {
    const VectorNd q = trial.lumpedQ(i), qdot = trial.lumpedQDot(i), qddot = trial.lumpedQDDot(i);
    // The box's own dynamics first: after lift-off the hands supply exactly that.
    std::fill(f_ext.begin(), f_ext.end(), SpatialVector::Zero());
    InverseDynamics(m, data, q, qdot, qddot, tau, &f_ext);
    const double box_fx = tau[c.box_x], box_fz = tau[c.box_z], box_my = tau[c.box_pitch];
    double feet_fx, feet_fz, cop_x, cop_z;
    trial.feetForce(i, feet_fx, feet_fz, cop_x, cop_z);
    f_ext[human_only.foot] = planarForceAt(Vector3d(cop_x, 0., cop_z), feet_fx, feet_fz, 0.);
    const Vector3d wrist =
        CalcBodyToBaseCoordinates<double>(m, data, q, human_only.hand, Vector3d(0., 0., 0.));
    if (i <= last_loaded) {
      // The plate's loss of supporting force is what the hands carry (README §4).
      const double plate_fx = trial.plates(i, 1);
      const double plate_fz = trial.plates(i, 3) - trial.plates(0, 3);
      f_ext[human_only.hand] = planarForceAt(wrist, -plate_fx, plate_fz, 0.);
    } else {
      f_ext[human_only.hand] = planarForceAt(wrist, -box_fx, -box_fz, -box_my);
    }
    InverseDynamics(m, data, q, qdot, qddot, tau, &f_ext);
    r.time.push_back(trial.time[i]);
    r.q.push_back(q);
    r.qdot.push_back(qdot);
    r.tau.push_back(tau);
    r.activations.push_back(muscles.activationsFor(q, qdot, tau));
    VectorNd undamped = tau;
    undamped[c.hip] -= muscles.damping(0) * qdot[c.hip];
    r.peak_hip_extensor_activation_without_damping =
        std::max(r.peak_hip_extensor_activation_without_damping,
                 muscles.activationsFor(q, qdot, undamped)[0]);
    r.residual_fx.push_back(tau[c.pelvis_x]);
    r.residual_fz.push_back(tau[c.pelvis_z]);
    r.residual_my.push_back(tau[c.pelvis_pitch]);
  }
  // Statistics over rows 1 ... end (row 0 repeats row 1's derivatives).
  const auto tail = [](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + 1, v.end());
  };
  const std::vector<double> t = tail(r.time);
  r.fx = absoluteStatistics(tail(r.residual_fx), t);
  r.fz = absoluteStatistics(tail(r.residual_fz), t);
  r.my = absoluteStatistics(tail(r.residual_my), t);
  std::vector<double> afx, afz, amy;
  for (int i = 1; i < rows; ++i)
    afx.push_back(trial.tau(i, 3)), afz.push_back(trial.tau(i, 4)), amy.push_back(trial.tau(i, 5));
  r.authors_fx = absoluteStatistics(afx, t);
  r.authors_fz = absoluteStatistics(afz, t);
  r.authors_my = absoluteStatistics(amy, t);

  const double deg = 180. / M_PI;
  r.peak_activation.assign(LiftMuscles::kMtgCount, 0.);
  for (int i = 0; i < rows; ++i) {
    const VectorNd& q = r.q[i];
    const VectorNd& tau_i = r.tau[i];
    const double t_i = r.time[i];
    const double lumbar = (q[c.lumbar1] + q[c.lumbar2]) * deg;
    if (i == 0 || lumbar > r.peak_lumbar_flexion_deg)
      r.peak_lumbar_flexion_deg = lumbar, r.peak_lumbar_flexion_time = t_i;
    if (i == 0 || tau_i[c.lumbar1] < r.peak_l5s1_extension_moment)
      r.peak_l5s1_extension_moment = tau_i[c.lumbar1], r.peak_l5s1_time = t_i;
    if (i == 0 || q[c.knee] * deg > r.peak_knee_flexion_deg)
      r.peak_knee_flexion_deg = q[c.knee] * deg, r.peak_knee_flexion_time = t_i;
    if (i == 0 || std::fabs(tau_i[c.knee]) > std::fabs(r.peak_knee_torque))
      r.peak_knee_torque = tau_i[c.knee], r.peak_knee_torque_time = t_i;
    if (i == 0 || -q[c.hip] * deg > r.peak_hip_flexion_deg)
      r.peak_hip_flexion_deg = -q[c.hip] * deg;
    if (i == 0 || std::fabs(tau_i[c.hip]) > std::fabs(r.peak_hip_torque))
      r.peak_hip_torque = tau_i[c.hip];
    for (int k = 0; k < LiftMuscles::kMtgCount; ++k)
      r.peak_activation[k] = std::max(r.peak_activation[k], r.activations[i][k]);
    if (r.activations[i][0] > r.peak_hip_extensor_activation)
      r.peak_hip_extensor_activation = r.activations[i][0],
      r.peak_hip_extensor_activation_time = t_i;
  }
  return r;
}

}  // namespace lift
}  // namespace sinew
