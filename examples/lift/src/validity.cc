// Physical validity checks of a lift solution (see validity.h).
#include "lift/validity.h"

#include <rbdl/rbdl_errors.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace sinew {
namespace lift {

using namespace RigidBodyDynamics;
using RigidBodyDynamics::Math::Vector3d;

namespace {

constexpr double kDeg = M_PI / 180.;

std::string at(const std::string& what, double t) {
  std::ostringstream s;
  s << what << " at " << std::fixed << std::setprecision(2) << t << " s";
  return s.str();
}

std::string number(double value, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << value;
  return s.str();
}

/// Whether the segments p1-p2 and q1-q2 of the sagittal plane (x, z) cross.
bool segmentsCross(const Vector3d& p1, const Vector3d& p2, const Vector3d& q1, const Vector3d& q2) {
  const auto side = [](const Vector3d& a, const Vector3d& b, const Vector3d& c) {
    return (b.x() - a.x()) * (c.z() - a.z()) - (b.z() - a.z()) * (c.x() - a.x());
  };
  const double d1 = side(q1, q2, p1), d2 = side(q1, q2, p2), d3 = side(p1, p2, q1),
               d4 = side(p1, p2, q2);
  return d1 * d2 < 0. && d3 * d4 < 0.;
}

/// Whether the sagittal point p lies inside the convex polygon `corners` (in order).
bool inside(const Vector3d& p, const std::vector<Vector3d>& corners) {
  double sign = 0.;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vector3d& a = corners[k];
    const Vector3d& b = corners[(k + 1) % corners.size()];
    const double s = (b.x() - a.x()) * (p.z() - a.z()) - (b.z() - a.z()) * (p.x() - a.x());
    if (sign == 0.) sign = s;
    if (s * sign < 0.) return false;
  }
  return true;
}

/// Whether `value` sits on `bound` (relative to the bound's size, at least 1).
bool onBound(double value, double bound, double tolerance) {
  return std::fabs(value - bound) <= tolerance * std::max(1., std::fabs(bound));
}

}  // namespace

const std::vector<JointRange>& physiologicalRanges() {
  // AAOS normal active ranges (degrees) + 10 at each end, in model signs
  // (hip, shoulder and elbow flexion < 0; knee, lumbar and neck flexion > 0;
  // ankle plantarflexion > 0; wrist ulnar deviation > 0).
  static const std::vector<JointRange> ranges = {
      {"hip", -130. * kDeg, 40. * kDeg, "flexion", "extension"},
      {"knee", -10. * kDeg, 145. * kDeg, "hyperextension", "flexion"},
      {"ankle", -30. * kDeg, 60. * kDeg, "dorsiflexion", "plantarflexion"},
      {"lumbar", -35. * kDeg, 70. * kDeg, "extension", "flexion"},
      {"neck", -55. * kDeg, 55. * kDeg, "extension", "flexion"},
      {"shoulder", -190. * kDeg, 70. * kDeg, "flexion", "extension"},
      {"elbow", -160. * kDeg, 10. * kDeg, "flexion", "hyperextension"},
      {"wrist", -30. * kDeg, 40. * kDeg, "radial deviation", "ulnar deviation"}};
  return ranges;
}

ValidityReport checkValidity(const LiftModel& lift, const LiftMuscles& muscles,
                             const std::vector<SolutionSample>& samples, const NodeBounds& nodes,
                             const ValidityThresholds& limits) {
  const Coordinates& c = lift.coordinates();
  const int n = static_cast<int>(lift.dofCount());
  if (samples.empty())
    throw Errors::RBDLInvalidParameterError("checkValidity: expected samples, got none");
  for (const SolutionSample& s : samples)
    if (s.q.size() != n || s.qdot.size() != n || s.u.size() < LiftMuscles::kMtgCount) {
      std::ostringstream msg;
      msg << "checkValidity: the sample at " << s.t << " s has " << s.q.size() << " + "
          << s.qdot.size() << " state entries and " << s.u.size() << " controls, expected " << n
          << " + " << n << " and at least " << LiftMuscles::kMtgCount;
      throw Errors::RBDLSizeMismatchError(msg.str());
    }
  ValidityReport report;
  report.node_count = static_cast<int>(nodes.states.size());

  // Heights above the floor, over every sample.
  LiftModel kinematics(lift.which());
  Model& model = kinematics.mutableModel();
  const std::vector<LiftModel::NamedPoint> points = lift.stickFigurePoints();
  const double floor = lift.floorHeight();
  report.lowest_box_point_m = report.lowest_body_point_m = std::numeric_limits<double>::infinity();
  for (const SolutionSample& s : samples) {
    bool first = true;
    for (const LiftModel::NamedPoint& p : points) {
      if (p.part == LiftModel::NamedPoint::Part::Exo || (p.body == lift.foot && p.name != "ankle"))
        continue;
      const double height =
          CalcBodyToBaseCoordinates(model, s.q, p.body, p.point, first).z() - floor;
      first = false;
      const bool box = p.part == LiftModel::NamedPoint::Part::Box;
      double& lowest = box ? report.lowest_box_point_m : report.lowest_body_point_m;
      if (height < lowest) {
        lowest = height;
        (box ? report.lowest_box_point_at : report.lowest_body_point_at) = at(p.name, s.t);
      }
    }
  }
  // The box against the legs: a leg segment (foot, shank, thigh) crossing the
  // box's outline, or a joint inside it, is a body through the box.
  const std::vector<std::pair<std::string, std::string>> legs = {
      {"heel", "toe"}, {"ankle", "knee"}, {"knee", "hip"}};
  const auto at_point = [&](const std::string& name) {
    return *std::find_if(points.begin(), points.end(),
                         [&](const LiftModel::NamedPoint& p) { return p.name == name; });
  };
  for (const SolutionSample& s : samples) {
    if (s.phase < 2) continue;  // the box rests in front of the feet before the lift
    std::vector<Vector3d> box;
    for (const char* corner : {"box1", "box2", "box3", "box4"}) {
      const LiftModel::NamedPoint& p = at_point(corner);
      box.push_back(CalcBodyToBaseCoordinates(model, s.q, p.body, p.point, box.empty()));
    }
    std::string hit;
    for (const auto& leg : legs) {
      const LiftModel::NamedPoint &a = at_point(leg.first), &b = at_point(leg.second);
      const Vector3d pa = CalcBodyToBaseCoordinates(model, s.q, a.body, a.point, false);
      const Vector3d pb = CalcBodyToBaseCoordinates(model, s.q, b.body, b.point, false);
      bool crosses = inside(pa, box) || inside(pb, box);
      for (size_t k = 0; k < box.size() && !crosses; ++k)
        crosses = segmentsCross(pa, pb, box[k], box[(k + 1) % box.size()]);
      if (crosses) hit = leg.first + "-" + leg.second;
    }
    if (!hit.empty()) {
      report.box_leg_overlap_at = at("the " + hit + " segment", s.t);
      break;
    }
  }
  if (!report.box_leg_overlap_at.empty())
    report.failures.push_back("the box overlaps the legs (" + report.box_leg_overlap_at + ")");
  if (report.lowest_box_point_m < -limits.floor_tolerance_m)
    report.failures.push_back("the box goes " + number(-report.lowest_box_point_m * 1000.) +
                              " mm below the floor (" + report.lowest_box_point_at + ")");
  if (report.lowest_body_point_m < -limits.floor_tolerance_m)
    report.failures.push_back("a body point goes " + number(-report.lowest_body_point_m * 1000.) +
                              " mm below the floor (" + report.lowest_body_point_at + ")");

  // Joint angles against their physiological ranges.
  for (const JointRange& r : physiologicalRanges()) {
    const std::string name = r.joint;
    const auto angle = [&](const VectorNd& q) {
      if (name == "lumbar") return q[c.lumbar1] + q[c.lumbar2];
      const std::array<const char*, 9>& names = LiftMuscles::jointNames();
      const size_t j = static_cast<size_t>(
          std::find_if(names.begin(), names.end(), [&](const char* x) { return name == x; }) -
          names.begin());
      return q[c.actuatedHumanJoints()[j]];
    };
    ValidityReport::JointPeak peak{name, 1e9, -1e9, r.lower / kDeg, r.upper / kDeg, true};
    double t_min = 0., t_max = 0.;
    for (const SolutionSample& s : samples) {
      const double a = angle(s.q) / kDeg;
      if (a < peak.min_deg) peak.min_deg = a, t_min = s.t;
      if (a > peak.max_deg) peak.max_deg = a, t_max = s.t;
    }
    if (peak.min_deg < peak.range_lower_deg - limits.range_tolerance_deg) {
      peak.within = false;
      report.failures.push_back(
          name + " " + r.lower_name + " reaches " + number(std::fabs(peak.min_deg)) + " deg (" +
          at("beyond " + number(std::fabs(peak.range_lower_deg)), t_min) + ")");
    }
    if (peak.max_deg > peak.range_upper_deg + limits.range_tolerance_deg) {
      peak.within = false;
      report.failures.push_back(
          name + " " + r.upper_name + " reaches " + number(std::fabs(peak.max_deg)) + " deg (" +
          at("beyond " + number(std::fabs(peak.range_upper_deg)), t_max) + ")");
    }
    report.joints.push_back(peak);
  }

  // The passive share of each joint's peak torque.
  const std::array<int, 9> joints = c.actuatedHumanJoints();
  for (size_t j = 0; j < joints.size(); ++j) {
    ValidityReport::PassiveShare share{LiftMuscles::jointNames()[j], 0., 0., 0.};
    double passive_at_peak = 0.;
    for (const SolutionSample& s : samples) {
      const VectorNd tau = muscles.netJointTorques(s.q, s.qdot, s.u.head(LiftMuscles::kMtgCount));
      const double joint_tau = tau[joints[j]];
      if (std::fabs(joint_tau) > std::fabs(share.peak_torque)) {
        share.peak_torque = joint_tau, share.t = s.t;
        passive_at_peak = muscles.mtgTorque(static_cast<int>(2 * j), s.q, s.qdot, 0.) +
                          muscles.mtgTorque(static_cast<int>(2 * j + 1), s.q, s.qdot, 0.);
      }
    }
    share.share = share.peak_torque != 0. ? passive_at_peak / share.peak_torque : 0.;
    if (std::fabs(share.peak_torque) >= limits.min_peak_torque &&
        share.share > limits.max_passive_share)
      report.warnings.push_back(share.joint + ": passive MTG torque carries " +
                                number(100. * share.share) + " % of its peak torque " +
                                number(share.peak_torque) + " N m (" + at("", share.t).substr(1) +
                                ")");
    report.passive.push_back(share);
  }

  // Nodes on bounds: states and controls at their box bounds, phase durations
  // at theirs.
  const auto count = [&](const std::vector<VectorNd>& values, const VectorNd& lower,
                         const VectorNd& upper, const std::vector<std::string>& names) {
    for (Eigen::Index i = 0; i < lower.size(); ++i) {
      BoundContact b{names.at(static_cast<size_t>(i))};
      if (lower[i] == upper[i]) continue;  // fixed, not a free value on a bound
      for (const VectorNd& v : values) {
        b.lower_nodes += onBound(v[i], lower[i], limits.bound_tolerance);
        b.upper_nodes += onBound(v[i], upper[i], limits.bound_tolerance);
      }
      if (b.lower_nodes + b.upper_nodes == 0) continue;
      const int most = std::max(b.lower_nodes, b.upper_nodes);
      const bool control = b.name.rfind("u_", 0) == 0;
      // Activations at 0 are muscles at rest, not a saturated actuator.
      const bool resting_muscle =
          control && b.name.find("motor") == std::string::npos && b.upper_nodes == 0;
      if (!resting_muscle && most > limits.max_nodes_on_bound * static_cast<double>(values.size()))
        report.failures.push_back(b.name + " sits on its " +
                                  (b.upper_nodes >= b.lower_nodes ? "upper" : "lower") +
                                  " bound at " + std::to_string(most) + " of " +
                                  std::to_string(values.size()) + " nodes");
      report.bounds.push_back(b);
    }
  };
  count(nodes.states, nodes.state_lower, nodes.state_upper, nodes.state_names);
  count(nodes.controls, nodes.control_lower, nodes.control_upper, nodes.control_names);
  for (size_t p = 0; p < nodes.durations.size(); ++p) {
    if (nodes.duration_lower[p] == nodes.duration_upper[p]) continue;
    BoundContact b{"h" + std::to_string(p + 1)};
    b.lower_nodes = onBound(nodes.durations[p], nodes.duration_lower[p], limits.bound_tolerance);
    b.upper_nodes = onBound(nodes.durations[p], nodes.duration_upper[p], limits.bound_tolerance);
    if (b.lower_nodes + b.upper_nodes > 0) report.bounds.push_back(b);
  }
  return report;
}

JsonObject ValidityReport::toJson() const {
  JsonObject j;
  j.add("valid", valid())
      .add("lowest_box_point_above_floor_m", lowest_box_point_m)
      .add("lowest_box_point", lowest_box_point_at)
      .add("lowest_body_point_above_floor_m", lowest_body_point_m)
      .add("lowest_body_point", lowest_body_point_at)
      .add("box_leg_overlap", box_leg_overlap_at);
  JsonObject angles, passive_shares, on_bounds, reasons;
  for (const JointPeak& p : joints) {
    JsonObject o;
    o.add("min_deg", p.min_deg)
        .add("max_deg", p.max_deg)
        .add("range_deg", std::vector<double>{p.range_lower_deg, p.range_upper_deg})
        .add("within_range", p.within);
    angles.add(p.joint, o);
  }
  for (const PassiveShare& p : passive) {
    JsonObject o;
    o.add("share", p.share).add("peak_torque_Nm", p.peak_torque).add("t_s", p.t);
    passive_shares.add(p.joint, o);
  }
  for (const BoundContact& b : bounds) {
    JsonObject o;
    o.add("lower", static_cast<double>(b.lower_nodes))
        .add("upper", static_cast<double>(b.upper_nodes));
    on_bounds.add(b.name, o);
  }
  JsonObject notes;
  for (size_t k = 0; k < failures.size(); ++k)
    reasons.add(std::to_string(k + 1), failures[k]);
  for (size_t k = 0; k < warnings.size(); ++k)
    notes.add(std::to_string(k + 1), warnings[k]);
  j.add("joint_angles", angles)
      .add("passive_share_of_peak_torque", passive_shares)
      .add("nodes_on_bounds", on_bounds)
      .add("node_count", static_cast<double>(node_count))
      .add("failures", reasons)
      .add("warnings", notes);
  return j;
}

}  // namespace lift
}  // namespace sinew
