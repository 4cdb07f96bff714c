// The authors' converged solutions of the lift OCP (data/authors-solutions/,
// MUSCOD-II results files): reading them and mapping them onto this project's
// coordinates, for validation and as warm starts.
#ifndef SINEW_LIFT_AUTHORS_SOLUTION_H
#define SINEW_LIFT_AUTHORS_SOLUTION_H

#include "lift/lift_model.h"

#include <ocp/multiple_shooting.h>

#include <map>
#include <string>
#include <vector>

namespace sinew {
namespace lift {

/// The blocks of a MUSCOD-II results file: each block name (e.g. "sd(0,3)",
/// "h", "obj") with its values in index order.
using MuscodBlocks = std::map<std::string, std::vector<double>>;

/// Reads a MUSCOD-II results file (lines "name(i,k)  ! comment" followed by
/// lines "index: value"; "*" lines are comments; a lone value after a name is
/// index 0). Throws RBDLInvalidFileError when the file cannot be opened and
/// RBDLFileParseError naming file and line for a malformed value line, an
/// index out of order or a value line before any block name.
MuscodBlocks readMuscodResults(const std::string& path);

/// One converged solution in this project's coordinates and units.
struct AuthorsSolution {
  Case which = Case::HumanOnly;
  double objective = 0.;           ///< the authors' objective, 1/4 integral of sum a^2 dt (s)
  double kkt_tolerance = 0.;       ///< the KKT tolerance MUSCOD-II reached
  std::vector<double> durations;   ///< phase durations h1, h2, h3 (s)
  std::vector<double> node_times;  ///< time of each of the 43 nodes (s)
  /// The nodes as a shooting trajectory: states [q; qdot] of LiftModel(which),
  /// controls at each node (18 activations, then the two motor commands with
  /// the exo). The authors' controls are piecewise linear and continuous, so
  /// the node values (u at the start of each interval, the last phase's end
  /// value at the last node) determine them.
  ocp::ShootingTrajectory trajectory;
  /// The authors' control slopes per interval (1/s), for checking continuity.
  std::vector<VectorNd> control_slopes;
};

/// Loads `directory`/wholebodylifter2d.txt of one case (the folder `human` or
/// `exo` of data/authors-solutions). The authors' exo x and z are the pelvis
/// module's origin minus the offset of their exo base frame (-0.019272,
/// 0.050797) m; here they are the module origin itself, so the offset is added.
/// Throws as readMuscodResults, and RBDLFileParseError naming the block when
/// one is missing or has the wrong size for the case.
AuthorsSolution loadAuthorsSolution(const std::string& directory, Case which);

/// The authors' dense human-only trajectory with torques
/// (wholebodylifter2d_augmented.txt): one row per sample, columns as in
/// wholebodylifter2d_augmented_columnNames.txt (time, 30 states, 18 controls,
/// 15 generalised forces, 18 active and 18 passive MTG torques, contact forces,
/// phase). Throws as readNumericCsv.
RigidBodyDynamics::Math::MatrixNd loadAuthorsAugmentedTrajectory(const std::string& directory);

/// Column offsets of the augmented file.
struct AugmentedColumns {
  static constexpr int time = 0, states = 1, controls = 31, tau = 49, active = 64, passive = 82;
};

}  // namespace lift
}  // namespace sinew

#endif
