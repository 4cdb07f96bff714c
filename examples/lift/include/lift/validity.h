// Physical validity of a lift solution: what a designer checks before trusting
// a prediction (docs/lift-study.md, "Validity checks"). A converged optimum of
// the NLP can still be physically impossible or anatomically implausible; these
// checks say so in summary.json and on the terminal.
#ifndef SINEW_LIFT_VALIDITY_H
#define SINEW_LIFT_VALIDITY_H

#include "lift/lift_model.h"
#include "lift/muscles.h"
#include "lift/output.h"

#include <string>
#include <vector>

namespace sinew {
namespace lift {

/// The physiological range of one joint in the model's coordinate and sign
/// (rad): `lower` <= q <= `upper`, with the clinical names of the two ends.
struct JointRange {
  const char* joint;  ///< "hip", ..., "wrist", or "lumbar" for lumbar 1 + lumbar 2
  double lower, upper;
  const char* lower_name;  ///< e.g. "flexion" for the hip (flexion < 0)
  const char* upper_name;
};

/// The ranges the checks use: the normal active ranges of motion of the
/// American Academy of Orthopaedic Surgeons (Greene & Heckman, The Clinical
/// Measurement of Joint Motion, 1994), widened by 10 degrees at each end for
/// passive motion and measurement spread; the lumbar range applies to the sum
/// of the two lumbar joints. Values in docs/lift-study.md.
const std::vector<JointRange>& physiologicalRanges();

/// One sample of a solution: time, phase (0-based), state and controls.
struct SolutionSample {
  double t;
  int phase;
  VectorNd q, qdot, u;
};

/// Where a state, a control or a phase duration sits on a bound.
struct BoundContact {
  std::string name;     ///< coordinate ("qdot_neck"), control ("u_hip_motor") or "h1"
  int lower_nodes = 0;  ///< nodes (or 1 for a duration) at the lower bound
  int upper_nodes = 0;  ///< nodes at the upper bound
};

/// The outcome of the checks.
struct ValidityReport {
  double lowest_box_point_m = 0.;   ///< lowest box corner above the floor (m), all samples
  std::string lowest_box_point_at;  ///< "box1 at 2.31 s"
  double lowest_body_point_m = 0.;  ///< lowest human point (feet excluded) above the floor (m)
  std::string lowest_body_point_at;
  /// Where a leg segment (foot, shank or thigh) first crosses the box's outline
  /// in phase 3 ("the ankle-knee segment at 2.31 s"); empty when never.
  std::string box_leg_overlap_at;
  struct JointPeak {
    std::string joint;
    double min_deg, max_deg;  ///< extreme angles over the samples (model sign, degrees)
    double range_lower_deg, range_upper_deg;
    bool within;
  };
  std::vector<JointPeak> joints;
  struct PassiveShare {
    std::string joint;
    double share;        ///< passive MTG torque / net joint torque at the joint's peak torque
    double peak_torque;  ///< N m, that peak (model sign)
    double t;            ///< s, its time
  };
  std::vector<PassiveShare> passive;
  std::vector<BoundContact> bounds;  ///< only entries with at least one node on a bound
  int node_count = 0;
  /// Human-readable reasons, one per failed check; empty when all pass.
  std::vector<std::string> failures;
  /// Findings that do not make the solution invalid but that a reader should
  /// see: a joint whose peak torque is carried mostly by passive MTG torque
  /// (physiological at full flexion, e.g. the lumbar flexion-relaxation, but
  /// also the signature of an optimum leaning on free passive torque).
  std::vector<std::string> warnings;
  bool valid() const { return failures.empty(); }
  JsonObject toJson() const;
};

/// Thresholds of the checks (defaults in docs/lift-study.md).
struct ValidityThresholds {
  /// Points may dip this far below the floor between nodes, where the floor
  /// rows do not hold (m; less than a shoe sole or the box base compresses).
  double floor_tolerance_m = 5e-3;
  /// Angles may pass a range by this much (degrees) between nodes, where the
  /// OCP's bounds do not hold.
  double range_tolerance_deg = 2.;
  double max_passive_share = 0.9;   ///< a joint whose passive torque carries more is a warning
  double min_peak_torque = 20.;     ///< N m: passive shares of smaller peaks are not checked
  double bound_tolerance = 1e-4;    ///< a value this close to a bound (relative) is on it
  double max_nodes_on_bound = 0.5;  ///< share of the nodes a state or control may sit on a bound
};

/// Node values of the solution with the NLP's bounds (for the bound checks).
struct NodeBounds {
  std::vector<VectorNd> states, controls;  ///< node values
  VectorNd state_lower, state_upper, control_lower, control_upper;
  std::vector<std::string> state_names, control_names;
  std::vector<double> durations, duration_lower, duration_upper;
};

/// Runs every check on the dense samples and the nodes. Throws
/// RBDLSizeMismatchError when a sample or node does not fit the model.
ValidityReport checkValidity(const LiftModel& lift, const LiftMuscles& muscles,
                             const std::vector<SolutionSample>& samples, const NodeBounds& nodes,
                             const ValidityThresholds& thresholds = ValidityThresholds());

}  // namespace lift
}  // namespace sinew

#endif
